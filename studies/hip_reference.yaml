# The hip angle's reference, with load feedback (docs/modelling-choices.md, hip feedback and PD rows; session 20): the
# hip feedback and the hip PD each read the joint angle (torso, shipped) or the leg angle from the vertical, at the
# slowest speed (the DS-walk) and the top (the unusual canters), k2 as shipped, seeds 0-5; read with
#   gaitsim sweep studies/hip_reference.yaml     -> results/hip_reference/ (48 episodes, about 2 min)
#   python studies/lag_budget.py results/hip_reference --by feedback.hip_reference --by pd.hip_reference
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.23, 2.7]
      feedback.hip_reference: [torso, vertical]
      pd.hip_reference: [torso, vertical]
      seed: [0, 1, 2, 3, 4, 5]
