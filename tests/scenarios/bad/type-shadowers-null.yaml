# expect: shadowers = null: must be a list of shadower maps (use [] for none)
version: 1
name: bad-example
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
shadowers:
