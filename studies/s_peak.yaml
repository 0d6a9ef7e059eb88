# Gaps 6 and 2, session 34: a larger tonic input only where the canters are. s 2.3 at the 1.48 m/s point puts the
# canters in their own 3x3 cells (studies/swing_s_alone_band.yaml) but tilts every trot from 1.3 m/s up nose-up, and
# that tilt is already the k2 = 0 trot's (docs/reproduction.md, section 6, gap 2). Here the shipped path gets one more
# point between 1.48 and 1.85 m/s, at 1.60 or 1.70 m/s, with s 2.0 or 2.3 there and the shipped s 1.71 at its neighbours, so the
# trots at and below 1.48 m/s keep the shipped values. The new point's stance hip target and gain are the shipped
# path's, interpolated at its speed, so its label is the k2 = 0 speed to about 1% (the scorer's --speed column says).
# Four paths (the scorer's joint 1-4), k2 = 0.07 seeds 0-3 and the k2 = 0 control at seed 0, ten targets 1.3-2.0 m/s.
# A probe, not a candidate.
#   gaitsim sweep studies/s_peak.yaml   -> results/s_peak/ (200 episodes, about 8 min on 2 cores)
#   python studies/sensitivity.py results/s_peak --speed
base: s_peak_model.yaml  # path 4's nine-point speed map; the zip below moves its point 5
duration: 20
analysis:
  warmup: 5
sweep:
  # the four paths: the new point at 1.60 or 1.70 m/s (its stance hip the shipped path's there), s 2.0 or 2.3
  - zip: &paths
      speed_map.5.speed: [1.6, 1.6, 1.7, 1.7]
      speed_map.5.stance_hip_target: [-0.932, -0.932, -0.959, -0.959]
      speed_map.5.stance_hip_kp: [11.65, 11.65, 12.19, 12.19]
      speed_map.5.s: [2.0, 2.3, 2.0, 2.3]
    grid:  # k2 = 0.07, seeds 0-3
      speed: [1.3, 1.48, 1.52, 1.55, 1.6, 1.65, 1.7, 1.78, 1.85, 2.0]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - zip: *paths
    grid:  # the k2 = 0 control, seed 0
      speed: [1.3, 1.48, 1.52, 1.55, 1.6, 1.65, 1.7, 1.78, 1.85, 2.0]
      feedback.k2: [0.0]
      seed: [0]
