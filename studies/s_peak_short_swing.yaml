# Gaps 6 and 2, session 35: path 4 (studies/s_peak_model.yaml: a speed-map point at 1.70 m/s with s 2.0) with that
# point's swing leg shorter. Session 34 found that path 4's trots at 1.55-1.61 m/s tilt over one pair because the larger
# s runs the k2 = 0 trot nose-up there (studies/basic_tilt.py), and that a longer swing leg does the same; so a shorter
# swing leg at the same point may level the trot below the canters and keep them. Four paths (the scorer's joint 1-4):
# the 1.70 m/s point's swing leg 0.111 or 0.105 m, with s 2.0 or 2.15; k2 = 0.07 seeds 0-3 and the k2 = 0 control at
# seed 0, the same ten targets 1.3-2.0 m/s as studies/s_peak.yaml. A probe, not a candidate.
#   gaitsim sweep studies/s_peak_short_swing.yaml   -> results/s_peak_short_swing/ (200 episodes, about 6.5 min on 2 cores)
#   python studies/sensitivity.py results/s_peak_short_swing --speed
#   python studies/basic_tilt.py results/s_peak_short_swing
base: s_peak_model.yaml  # path 4's nine-point speed map; the zip below moves its point 5
duration: 20
analysis:
  warmup: 5
sweep:
  - zip: &paths
      speed_map.5.swing_length_target: [0.111, 0.105, 0.111, 0.105]
      speed_map.5.s: [2.0, 2.0, 2.15, 2.15]
    grid:  # k2 = 0.07, seeds 0-3
      speed: [1.3, 1.48, 1.52, 1.55, 1.6, 1.65, 1.7, 1.78, 1.85, 2.0]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - zip: *paths
    grid:  # the k2 = 0 control, seed 0
      speed: [1.3, 1.48, 1.52, 1.55, 1.6, 1.65, 1.7, 1.78, 1.85, 2.0]
      feedback.k2: [0.0]
      seed: [0]
