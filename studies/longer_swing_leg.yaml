# Gap 2 (canters at 1.5 m/s, the paper's 2.2), session 32: the speed-path sensitivity (studies/sensitivity_speed_path.yaml)
# found the swing leg 10% longer at every point (0.129 m up to 1.85 m/s, 0.117 / 0.105 m at the top two) cantering
# at 1.8 m/s, but galloping at the top instead of the unusual canters. Does the longer swing leg below 1.85 m/s
# keep the canters up with the shipped top (0.106 / 0.095 m) or with only the top point shipped (0.117 / 0.095 m)?
# A probe, not a candidate: k2 = 0.07 seeds 0-3 and k2 = 0 seed 0, nine targets.
#   gaitsim sweep studies/longer_swing_leg.yaml   -> results/longer_swing_leg/ (135 episodes, about 5 min)
#   python studies/sensitivity.py results/longer_swing_leg --speed   (the two paths are its "joint 1" and "joint 2")
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:  # the shipped model
      speed: [0.23, 1.08, 1.55, 1.7, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0, 1, 2, 3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # 0.129 m to 1.85 m/s, the top as shipped
      speed_map.0.swing_length_target: [0.1287]
      speed_map.1.swing_length_target: [0.1287]
      speed_map.2.swing_length_target: [0.1287]
      speed_map.3.swing_length_target: [0.1287]
      speed_map.4.swing_length_target: [0.1287]
      speed_map.5.swing_length_target: [0.1287]
      speed_map.6.swing_length_target: [0.106]
      speed_map.7.swing_length_target: [0.095]
      speed: [0.23, 1.08, 1.55, 1.7, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0, 1, 2, 3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # 0.129 m to 1.85 m/s, 0.117 m at 2.26, 0.095 m at 2.7
      speed_map.0.swing_length_target: [0.1287]
      speed_map.1.swing_length_target: [0.1287]
      speed_map.2.swing_length_target: [0.1287]
      speed_map.3.swing_length_target: [0.1287]
      speed_map.4.swing_length_target: [0.1287]
      speed_map.5.swing_length_target: [0.1287]
      speed_map.6.swing_length_target: [0.1166]
      speed_map.7.swing_length_target: [0.095]
      speed: [0.23, 1.08, 1.55, 1.7, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0, 1, 2, 3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
