# expect: :4:16: robots.hunter.simulated = {rate_hz: 50}: describes the stand-in process of a ros2 or observed robot (mocam run --simulate-robots); a sim robot is simulated inside its agent
robots:
  hunter:
    simulated: {rate_hz: 50}
