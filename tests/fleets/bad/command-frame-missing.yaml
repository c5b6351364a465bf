# expect: :5:14: robots.hunter_h.command.frame: required key is missing: body (forward speed linear.x and turn rate angular.z of a differential drive) or world (linear.x, linear.y of a holonomic robot)
robots:
  hunter_h:
    plant: ros2
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist}
    pose: {topic: /a/pose, type: geometry_msgs/msg/PoseStamped}
