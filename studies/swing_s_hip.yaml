# Gap 2, session 33, after studies/swing_s_level.yaml (no stance leg gain or swing leg length at the 1.48 m/s point levels
# path 3's nose-up trots without an LS pattern or the canters coming back): the stance hip at the 1.48 m/s point, a
# shallower target with a higher gain (the 0.46 m/s point's change that levelled the slow trot's feet, gap 5), on path
# 3 (s 2.3 at 1.48, the swing leg 0.129 m at 1.85). Four paths (the scorer's joint 1-4), k2 = 0.07 seeds 0-3 and k2 =
# 0 seed 0, eleven targets 1.3-2.7 m/s. A probe, not a candidate.
#   gaitsim sweep studies/swing_s_hip.yaml   -> results/swing_s_hip/ (220 episodes, about 9 min on 2 cores)
#   python studies/sensitivity.py results/swing_s_hip --speed
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:  # the stance hip -0.8 rad / 12.5 N m/rad at 1.48
      speed_map.4.s: [2.3]
      speed_map.4.stance_hip_target: [-0.8]
      speed_map.4.stance_hip_kp: [12.5]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # the stance hip -0.7 rad / 14 N m/rad at 1.48
      speed_map.4.s: [2.3]
      speed_map.4.stance_hip_target: [-0.7]
      speed_map.4.stance_hip_kp: [14.0]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # the stance hip -0.6 rad / 16 N m/rad at 1.48
      speed_map.4.s: [2.3]
      speed_map.4.stance_hip_target: [-0.6]
      speed_map.4.stance_hip_kp: [16.0]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # s 2.15 and the stance hip -0.7 rad / 14 N m/rad at 1.48
      speed_map.4.s: [2.15]
      speed_map.4.stance_hip_target: [-0.7]
      speed_map.4.stance_hip_kp: [14.0]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
