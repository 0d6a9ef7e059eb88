# Gap 2, session 33, after studies/swing_s_path.yaml: its path 3 (s 2.3 at the 1.48 m/s point, the swing leg 0.129 m at
# the 1.85 m/s point) trots to 1.65 m/s measured, canters at 1.73-1.80 and gallops from 1.96, but its trots at
# 1.43-1.65 m/s run nose-up (late-stance pitch -0.014 rad over both pairs, the LS-walk's 3x3 cell). Which second speed
# parameter at the 1.48 m/s point levels them? Four paths on path 3 (the scorer's joint 1-4): the stance leg 1300 N/m
# at 1.48, 1300 at 1.48 and 1.85, 1700 at 1.48 (shipped 1500), or the swing leg 0.112 m at 1.48 (shipped 0.117).
# k2 = 0.07 seeds 0-3 and k2 = 0 seed 0, eleven targets 1.3-2.7 m/s. A probe, not a candidate.
#   gaitsim sweep studies/swing_s_level.yaml   -> results/swing_s_level/ (220 episodes, about 9 min on 2 cores)
#   python studies/sensitivity.py results/swing_s_level --speed
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:  # the stance leg 1300 N/m at 1.48
      speed_map.4.s: [2.3]
      speed_map.5.swing_length_target: [0.129]
      speed_map.4.stance_length_kp: [1300]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # the stance leg 1300 N/m at 1.48 and 1.85
      speed_map.4.s: [2.3]
      speed_map.5.swing_length_target: [0.129]
      speed_map.4.stance_length_kp: [1300]
      speed_map.5.stance_length_kp: [1300]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # the swing leg 0.112 m at 1.48
      speed_map.4.s: [2.3]
      speed_map.5.swing_length_target: [0.129]
      speed_map.4.swing_length_target: [0.112]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # the stance leg 1700 N/m at 1.48
      speed_map.4.s: [2.3]
      speed_map.5.swing_length_target: [0.129]
      speed_map.4.stance_length_kp: [1700]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
