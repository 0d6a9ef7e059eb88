# Trot without leg-loading feedback (k2 = 0): the paper's "basic model" that always trots.
name: trot
speed: 1.1
duration: 20
seed: 0
feedback:
  k1: 3.0
  k2: 0.0
model:
  urdf: ../urdf/quadruped/quadruped.urdf
physics:
  timestep: 0.001
  solver_iterations: 50
