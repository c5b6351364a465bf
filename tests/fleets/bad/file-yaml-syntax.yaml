# expect: :3:1: not valid YAML: end of map flow not found
robots: {hunter: {plant: ros2}
