# A fleet that only places processes: every robot simulated inside its agent.
# scenario: deploy/scenarios/paper-scenario-1.yaml
coordinator: {host: h1}
robots:
  prey: {host: h2}
  hunter: {host: h3}
