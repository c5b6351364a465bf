# expect: :4:13: robots.hunter_x: no robot of the scenario SCENARIO has this id; its robots: prey_a, prey_b, hunter_u, hunter_h, hunter_free, hunter_u_free_turn
# scenario: tests/fleets/scenarios/realtime-mixed.yaml
robots:
  hunter_x: {host: h2}
