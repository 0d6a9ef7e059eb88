# A 2 s episode for smoke tests.
name: smoke
speed: 1.1
duration: 2
seed: 0
analysis:
  warmup: 0.5
model:
  urdf: ../urdf/quadruped/quadruped.urdf
