# deploy/scenarios/paper-scenario-1.yaml on three hosts (run_across.sh --placement):
# the coordinator and the recorder (and a discovery server, if one is used) on h1,
# each robot on a host of its own.
coordinator: h1
recorder: h1
discovery_server: h1
robots:
  prey: h2
  hunter: h3
