# studies/walk_pitch_damper.yaml on the held-out seeds 30-47 (k2 = 0.07; 0, 1, 2 and 5 N m s/rad): does damping the
# body's pitching remove the DS-walk for initial states that chose nothing? (docs/reproduction.md, section 4, "Which
# part of the swing"; gap 4). Read with
#   gaitsim sweep studies/walk_pitch_damper_held_out.yaml  -> results/walk_pitch_damper_held_out/ (72 episodes, 3 min)
#   python studies/lag_budget.py results/walk_pitch_damper_held_out --by perturbation.pitch_damping
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.23]
      feedback.k2: [0.07]
      perturbation.pitch_damping: [0.0, 1.0, 2.0, 5.0]
      seed: [30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47]
