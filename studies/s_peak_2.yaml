# Gaps 6 and 2, session 34, second probe: studies/s_peak.yaml's best path (a new speed-map point at 1.70 m/s with s 2.0)
# moved a little: the point at 1.65 m/s with s 2.0, at 1.70 m/s with s 1.85 or 2.15, at 1.75 m/s with s 2.0 (its stance
# hip the shipped path's interpolated there). Four paths (the scorer's joint 1-4), k2 = 0.07 seeds 0-3 and the k2 = 0
# control at seed 0, the same ten targets 1.3-2.0 m/s. A probe, not a candidate.
#   gaitsim sweep studies/s_peak_2.yaml   -> results/s_peak_2/ (200 episodes, about 8 min on 2 cores)
#   python studies/sensitivity.py results/s_peak_2 --speed
base: s_peak_model.yaml  # path 4's nine-point speed map; the zip below moves its point 5
duration: 20
analysis:
  warmup: 5
sweep:
  # four paths: the new point at 1.65 m/s with s 2.0, at 1.70 m/s with s 1.85 or 2.15, at 1.75 m/s with s 2.0
  - zip: &paths
      speed_map.5.speed: [1.65, 1.7, 1.7, 1.75]
      speed_map.5.stance_hip_target: [-0.946, -0.959, -0.959, -0.973]
      speed_map.5.stance_hip_kp: [11.92, 12.19, 12.19, 12.46]
      speed_map.5.s: [2.0, 1.85, 2.15, 2.0]
    grid:  # k2 = 0.07, seeds 0-3
      speed: [1.3, 1.48, 1.52, 1.55, 1.6, 1.65, 1.7, 1.78, 1.85, 2.0]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - zip: *paths
    grid:  # the k2 = 0 control, seed 0
      speed: [1.3, 1.48, 1.52, 1.55, 1.6, 1.65, 1.7, 1.78, 1.85, 2.0]
      feedback.k2: [0.0]
      seed: [0]
