# Gap 2, session 33: where path 3's canter band begins and ends (s 2.3 at the 1.48 m/s point, the swing leg 0.129 m at
# the 1.85 m/s point; docs/reproduction.md, section 6, gap 2): six targets between the probes' 1.7-2.0 m/s, seeds 0-5
# with k2 = 0.07, the k2 = 0 control at seed 0. A probe, not a candidate.
#   gaitsim sweep studies/swing_s_band.yaml   -> results/swing_s_band/ (42 episodes, about 2 min on 2 cores)
#   python studies/sensitivity.py results/swing_s_band --speed
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed_map.4.s: [2.3]
      speed_map.5.swing_length_target: [0.129]
      speed: [1.74, 1.8, 1.9, 1.95, 2.05, 2.15]
    zip:  # k2 = 0.07 at seeds 0-5, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 4, 5, 0]
