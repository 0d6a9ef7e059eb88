# Where the fore-hind lift-off offset comes from (docs/reproduction.md, section 4, "Which part of the swing"): on
# gap 2's cand7g path (stance hip damped at 0.5 instead of 1 N m s/rad) the hind leg lifts off level with the fore
# without feedback, and its hind-first splits are held by the stance. The stance hip damping alone, on the shipped
# model (nothing else changed), at four speeds, k2 = 0 and as shipped, seeds 0-2; read with
#   gaitsim sweep studies/stance_hip_damping_lift_off.yaml   -> results/stance_hip_damping_lift_off/ (72 episodes)
#   python studies/lag_budget.py results/stance_hip_damping_lift_off --by pd.stance.hip_kd --by speed
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.23, 1.08, 1.55, 2.7]
      pd.stance.hip_kd: [0.5, 0.75, 1.0]
      feedback.k2: [0.0, 0.07]
      seed: [0, 1, 2]
