# A lead from studies/stance_hip_damping_lift_off.yaml (docs/reproduction.md, gap 6, cand7g point): with the stance hip
# damped at 0.75 instead of 1 N m s/rad the stance holds fore-first and hind-first splits alike. Which gaits appear
# over the shipped speed path's labels with only that changed (the speeds move up: the path is not re-tuned), k2 as
# shipped and 0 (the control), seeds 0-2; read with
#   gaitsim sweep studies/stance_hip_075_map.yaml   -> results/stance_hip_075_map/ (72 episodes, about 3 min)
#   python studies/lag_budget.py results/stance_hip_075_map --by speed
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
pd:
  stance:
    hip_kd: 0.75
sweep:
  - grid:
      speed: [0.23, 0.35, 0.46, 0.6, 0.74, 0.9, 1.08, 1.3, 1.48, 1.85, 2.26, 2.7]
      feedback.k2: [0.07, 0.0]
      seed: [0, 1, 2]
