# By which route does damping the body's pitching remove the slow DS-walk (studies/walk_pitch_damper.yaml; docs/
# reproduction.md, section 4, "Which part of the swing"; gap 4)? The pitch reaches the controller through the hip
# angles it reads: the hip feedback's and the hip PD's, each the joint angle (torso, shipped) or the leg angle from the
# vertical (which the pitch does not enter). Both references x the external pitch damper at 0, 2 and 5 N m s/rad, at
# 0.23 m/s, k2 = 0.07, seeds 0-5; read with
#   gaitsim sweep studies/walk_damper_route.yaml   -> results/walk_damper_route/ (72 episodes, about 3.5 min)
#   python studies/lag_budget.py results/walk_damper_route --by feedback.hip_reference --by pd.hip_reference
#          --by perturbation.pitch_damping
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.23]
      feedback.hip_reference: [torso, vertical]
      pd.hip_reference: [torso, vertical]
      perturbation.pitch_damping: [0.0, 2.0, 5.0]
      seed: [0, 1, 2, 3, 4, 5]
