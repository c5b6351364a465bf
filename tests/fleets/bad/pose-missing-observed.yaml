# expect: :4:5: robots.prey.pose: required key is missing for an observed robot: its pose source {topic, type}
robots:
  prey:
    plant: observed
