# Does the slow walks' fore-hind lift-off offset, which holds the DS-walk's split (docs/reproduction.md, section 4,
# "Which part of the swing"; gap 4), come with the body's pitching? An external pitch damper (perturbation.pitch_damping,
# torque = -D x pitch rate on the pitch hinge, from t = 0) at the slowest speed, k2 = 0.07 and k2 = 0 (the control),
# seeds 0-5, nothing else changed; read with
#   gaitsim sweep studies/walk_pitch_damper.yaml          -> results/walk_pitch_damper/ (72 episodes, about 3 min)
#   python studies/lag_budget.py results/walk_pitch_damper --by perturbation.pitch_damping
# (the sweep's report leaves damped episodes out of its tables; summary.csv lists them all).
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.23]
      feedback.k2: [0.07, 0.0]
      perturbation.pitch_damping: [0.0, 0.5, 1.0, 2.0, 5.0, 20.0]
      seed: [0, 1, 2, 3, 4, 5]
