# expect: :5:12: robots.hunter_h.plant = observed: only a shadowee may be observed (a robot mocam does not command); shadowers[1] 'hunter_h' of the scenario SCENARIO is a shadower
# scenario: tests/fleets/scenarios/realtime-mixed.yaml
robots:
  hunter_h:
    plant: observed
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
    simulated:
      path: {shape: circle, center: [0, 0], radius: 1}
