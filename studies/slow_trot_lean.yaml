# The slow trot's lean and the deceleration's walk (docs/reproduction.md, section 6, gap 5): the
# shipped 0.14 m/s^2 decelerations from the gallop (1.85 m/s) end in an LS-walk because the trot below
# about 0.5 m/s leans to the LS side (lags +0.02..+0.05). A probe of the 0.46 m/s speed point, which
# sets that trot: held-out ramp seeds 10-17 and the slow constant speeds, seeds 30-33.
#   gaitsim sweep studies/slow_trot_lean.yaml --set speed_map.1.stance_hip_target=-0.55 --out results/lean_X
base: ../configs/model.yaml
report: paper
physics:
  timestep: 0.001          # recorded at 1 ms, the shipped step until session 9 (studies/README.md, the time step)
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.23, 0.35, 0.46, 0.6]
      seed: [30, 31, 32, 33]
  - set: {duration: 27}
    grid:
      seed: [10, 11, 12, 13, 14, 15, 16, 17]
      speed:
        - {start: 1.85, end: 0.23, accel: 0.14, hold: 5}
