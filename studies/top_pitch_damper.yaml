# Do the unusual canters' hind-first splits, held by the hind leg lifting off further forward in the torso's frame
# (docs/reproduction.md, section 4, "Which part of the swing"; gap 3), need the body's pitching? An external pitch
# damper (perturbation.pitch_damping, torque = -D x pitch rate on the pitch hinge, from t = 0) at the top speed,
# k2 = 0.07, seeds 0-5, nothing else changed; read with
#   gaitsim sweep studies/top_pitch_damper.yaml          -> results/top_pitch_damper/ (30 episodes, about 1 min)
#   python studies/lag_budget.py results/top_pitch_damper --by perturbation.pitch_damping
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [2.7]
      feedback.k2: [0.07]
      perturbation.pitch_damping: [0.0, 0.5, 1.0, 2.0, 5.0]
      seed: [0, 1, 2, 3, 4, 5]
