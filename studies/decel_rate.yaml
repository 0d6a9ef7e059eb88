# The deceleration's rate and its final walk (docs/reproduction.md, section 6, gap 5): the shipped
# model from the gallop (1.85 m/s) down to 0.23 m/s at 0.2 and 0.3 m/s^2 (the paper's 0.14 is in
# studies/slow_trot_lean.yaml and studies/decel_history.yaml), held-out ramp seeds 10-17.
#   gaitsim sweep studies/decel_rate.yaml   -> results/decel_rate/ (16 episodes, under 1 min)
base: ../configs/model.yaml
report: paper
physics:
  timestep: 0.001          # recorded at 1 ms, the shipped step until session 9 (studies/README.md, the time step)
duration: 27
analysis:
  warmup: 5
sweep:
  - grid:
      seed: [10, 11, 12, 13, 14, 15, 16, 17]
      speed:
        - {start: 1.85, end: 0.23, accel: 0.2, hold: 5}
        - {start: 1.85, end: 0.23, accel: 0.3, hold: 5}
