# expect: :5:12: robots.prey.plant = observed: a run with a ros2 or observed robot runs in real time: run.mode of the scenario SCENARIO is lockstep (set run.mode: realtime)
# scenario: deploy/scenarios/paper-scenario-2-unicycle-hunter.yaml
robots:
  prey:
    plant: observed
    pose: {topic: /p/pose, type: geometry_msgs/msg/PoseStamped}
    simulated:
      path: {shape: circle, center: [0, 5], radius: 1}
