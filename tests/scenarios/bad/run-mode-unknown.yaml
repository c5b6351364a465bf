# expect: :5:9: run.mode = sometimes: must be one of: lockstep, realtime
version: 1
name: run-mode-unknown
run:
  mode: sometimes
shadowees:
  - id: prey
    position: [25, 0]
    target: [20, 25]
