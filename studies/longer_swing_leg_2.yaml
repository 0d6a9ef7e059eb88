# Gap 2, session 32, after studies/longer_swing_leg.yaml: a swing leg 0.129 m long from 0.23 to 1.85 m/s (the top as
# shipped) canters at 1.79 m/s and gallops at 1.96-2.43, but has an LS pattern at 1.51-1.65 m/s where the shipped
# model trots. Lengthen the swing leg only towards the 1.85 m/s point (the shipped 0.117 m below), so that the
# 1.5-1.7 m/s speeds keep the shipped leg: three paths, A / B / C (the scorer's joint 1 / 2 / 3), k2 = 0.07 seeds 0-3
# and k2 = 0 seed 0, eleven targets 1.3-2.7 m/s. A probe, not a candidate.
#   gaitsim sweep studies/longer_swing_leg_2.yaml   -> results/longer_swing_leg_2/ (165 episodes, about 6 min)
#   python studies/sensitivity.py results/longer_swing_leg_2 --speed
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:  # A: 0.129 m at the 1.85 m/s point only
      speed_map.0.swing_length_target: [0.117]
      speed_map.1.swing_length_target: [0.117]
      speed_map.2.swing_length_target: [0.117]
      speed_map.3.swing_length_target: [0.117]
      speed_map.4.swing_length_target: [0.117]
      speed_map.5.swing_length_target: [0.129]
      speed_map.6.swing_length_target: [0.106]
      speed_map.7.swing_length_target: [0.095]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0, 1, 2, 3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # B: 0.123 m at 1.48, 0.129 m at 1.85
      speed_map.0.swing_length_target: [0.117]
      speed_map.1.swing_length_target: [0.117]
      speed_map.2.swing_length_target: [0.117]
      speed_map.3.swing_length_target: [0.117]
      speed_map.4.swing_length_target: [0.123]
      speed_map.5.swing_length_target: [0.129]
      speed_map.6.swing_length_target: [0.106]
      speed_map.7.swing_length_target: [0.095]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0, 1, 2, 3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # C: 0.135 m at the 1.85 m/s point only
      speed_map.0.swing_length_target: [0.117]
      speed_map.1.swing_length_target: [0.117]
      speed_map.2.swing_length_target: [0.117]
      speed_map.3.swing_length_target: [0.117]
      speed_map.4.swing_length_target: [0.117]
      speed_map.5.swing_length_target: [0.135]
      speed_map.6.swing_length_target: [0.106]
      speed_map.7.swing_length_target: [0.095]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0, 1, 2, 3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
