# A 2 s episode of the full model, for smoke tests.
base: model.yaml
name: smoke
speed: 1.1
duration: 2
analysis:
  warmup: 0.5
