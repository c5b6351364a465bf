# No robot listed: every robot of any scenario is sim.
# scenario: deploy/scenarios/paper-scenario-2.yaml
robots: {}
