# Gap 2, session 33, after studies/swing_s_hip.yaml: on path 3 (s 2.3 at the 1.48 m/s point, the swing leg 0.129 m at
# the 1.85 m/s point) a shallower, stiffer stance hip at the 1.48 m/s point levels the trot there but gives an LS
# pattern towards the 1.85 m/s point's steeper hip (-1.0 rad / 13 N m/rad). Shallower and stiffer at the 1.85 m/s
# point too: four paths (the scorer's joint 1-4), k2 = 0.07 seeds 0-3 and k2 = 0 seed 0, eleven targets 1.3-2.7 m/s
# (the targets are selectors here: a shallower hip is slower; the k2 = 0 control gives the measured speed).
# A probe, not a candidate.
#   gaitsim sweep studies/swing_s_hip_2.yaml   -> results/swing_s_hip_2/ (220 episodes, about 9 min on 2 cores)
#   python studies/sensitivity.py results/swing_s_hip_2 --speed
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:  # 1.48: s 2.3, -0.6 rad / 16 N m/rad; 1.85: -0.8 / 17
      speed_map.4.s: [2.3]
      speed_map.4.stance_hip_target: [-0.6]
      speed_map.4.stance_hip_kp: [16.0]
      speed_map.5.stance_hip_target: [-0.8]
      speed_map.5.stance_hip_kp: [17.0]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # 1.48: s 2.3, -0.6 / 16; 1.85: s 2.0, -0.8 / 17
      speed_map.4.s: [2.3]
      speed_map.4.stance_hip_target: [-0.6]
      speed_map.4.stance_hip_kp: [16.0]
      speed_map.5.stance_hip_target: [-0.8]
      speed_map.5.stance_hip_kp: [17.0]
      speed_map.5.s: [2.0]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # 1.48: s 2.3, -0.7 / 14; 1.85: -0.9 / 15
      speed_map.4.s: [2.3]
      speed_map.4.stance_hip_target: [-0.7]
      speed_map.4.stance_hip_kp: [14.0]
      speed_map.5.stance_hip_target: [-0.9]
      speed_map.5.stance_hip_kp: [15.0]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # 1.48: s 2.3, -0.6 / 16; 1.85: -0.9 / 15
      speed_map.4.s: [2.3]
      speed_map.4.stance_hip_target: [-0.6]
      speed_map.4.stance_hip_kp: [16.0]
      speed_map.5.stance_hip_target: [-0.9]
      speed_map.5.stance_hip_kp: [15.0]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
