# Does the canter band converge with the time step? (docs/reproduction.md, section 2, numerical
# settings): the band's constant speeds x seeds 0-11 at 1, 0.5 and 0.25 ms (the CPG's Euler step
# halves with the physics step), k2 = 0.07.
#   gaitsim sweep studies/canter_band_timestep.yaml   -> results/canter_band_timestep/ (about 5 min)
base: ../configs/model.yaml
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
  grid:
    speed: [1.5, 1.55, 1.6, 1.65]
    seed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
    physics.timestep: [0.001, 0.0005, 0.00025]
