# Gap 2, session 33, after studies/longer_swing_leg_2.yaml: path A (the swing leg 0.129 m at the 1.85 m/s point) canters
# at 1.60-1.79 m/s but keeps the shipped canters at 1.50 m/s, with trots between. A larger tonic input s at the 1.48
# m/s point alone turned 2 of 4 canters there into trots (section 6, gap 2, the route through the speed parameters):
# A with s 2.0 or 2.3 at the 1.48 m/s point, and 1.71 (shipped) or 2.0 at the 1.85 m/s point (s falls to the shipped
# 1.45 at 2.26 m/s). Four paths (the scorer's joint 1-4), k2 = 0.07 seeds 0-3 and k2 = 0 seed 0, eleven targets
# 1.3-2.7 m/s. A probe, not a candidate.
#   gaitsim sweep studies/swing_s_path.yaml   -> results/swing_s_path/ (220 episodes, about 9 min on 2 cores)
#   python studies/sensitivity.py results/swing_s_path --speed
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:  # A + s 2.0 at 1.48
      speed_map.4.s: [2.0]
      speed_map.5.s: [1.71]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # A + s 2.0 at 1.48 and 1.85
      speed_map.4.s: [2.0]
      speed_map.5.s: [2.0]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # A + s 2.3 at 1.48
      speed_map.4.s: [2.3]
      speed_map.5.s: [1.71]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # A + s 2.3 at 1.48, 2.0 at 1.85
      speed_map.4.s: [2.3]
      speed_map.5.s: [2.0]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
