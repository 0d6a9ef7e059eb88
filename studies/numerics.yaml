# Are the gaits physics or numerics? The same episodes with a halved time step (0.25 ms against the
# shipped 0.5 ms; before session 9, 1 ms against 0.5 ms) and doubled
# solver iterations (the CPG is integrated at the physics step, so the step halves for it too).
#   gaitsim sweep studies/numerics.yaml   -> results/numerics/ (about 6 min on 2 cores)
# Result in docs/reproduction.md, section 2 (numerical settings and contact).
base: ../configs/model.yaml
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
  grid:
    speed: [0.23, 1.08, 1.6, 1.85, 2.4, 2.7]
    feedback.k2: [0.07]
    seed: [0, 1, 2, 3]
    physics.timestep: [0.0005, 0.00025]
    physics.solver_iterations: [50, 100]
