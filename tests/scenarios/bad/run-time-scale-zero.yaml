# expect: run.time_scale = 0: must be > 0
version: 1
name: run-time-scale-zero
run:
  mode: realtime
  time_scale: 0
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
