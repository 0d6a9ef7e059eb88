# A 2 s episode of the full model, for smoke tests.
base: model.yaml
name: smoke
speed: 1.1
duration: 2
initial:
  startup: 0.5       # reach the target speed within the short episode
analysis:
  warmup: 0.5
