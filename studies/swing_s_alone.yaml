# Gap 2, session 33: is path 3's longer swing leg needed? (path 3 = s 2.3 at the 1.48 m/s point and the swing leg
# 0.129 m at the 1.85 m/s point; docs/reproduction.md, section 6, gap 2.) The larger s alone, the shipped swing leg
# (0.117 m): s 2.3 at the 1.48 m/s point, or at the 1.48 and 1.85 m/s points. Two paths (the scorer's joint 1-2), k2 =
# 0.07 seeds 0-3 and the k2 = 0 control at seed 0, eleven targets 1.3-2.7 m/s. A probe, not a candidate.
#   gaitsim sweep studies/swing_s_alone.yaml   -> results/swing_s_alone/ (110 episodes, about 5 min on 2 cores)
#   python studies/sensitivity.py results/swing_s_alone --speed
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:  # s 2.3 at 1.48 (one key: the scorer names it speed_map.4.s=2.3)
      speed_map.4.s: [2.3]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
  - grid:  # s 2.3 at 1.48 and 1.85
      speed_map.4.s: [2.3]
      speed_map.5.s: [2.3]
      speed: [1.3, 1.48, 1.55, 1.62, 1.7, 1.78, 1.85, 2.0, 2.26, 2.45, 2.7]
    zip:
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
