# expect: :4:14: robots.hunter.command = {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: wo…: only a ros2 robot is commanded over a topic; a sim robot is simulated inside its agent
robots:
  hunter:
    command: {topic: /a/cmd_vel, type: geometry_msgs/msg/Twist, frame: world}
