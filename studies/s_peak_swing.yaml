# Gaps 2 and 6, session 34: path 4 (studies/s_peak_model.yaml: s 2.0 at a speed-map point of its own at 1.70 m/s) with
# path A's longer swing leg (0.129 m at the 1.85 m/s point, index 6 here), the new point's swing leg kept at 0.117 m or
# set to 0.124 (the straight line from 0.117 at 1.48 to 0.129 at 1.85). Does the swing leg move path 4's canters, in
# their own cells, towards the paper's speed? Two paths (the scorer's joint 1-2), k2 = 0.07 seeds 0-3 and the k2 = 0
# control at seed 0, ten targets 1.48-2.1 m/s. A probe, not a candidate.
#   gaitsim sweep studies/s_peak_swing.yaml   -> results/s_peak_swing/ (100 episodes, about 4 min on 2 cores)
#   python studies/sensitivity.py results/s_peak_swing --speed
base: s_peak_model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed_map.5.swing_length_target: [0.117, 0.124]
      speed_map.6.swing_length_target: [0.129]
      speed: [1.48, 1.55, 1.6, 1.65, 1.7, 1.75, 1.8, 1.85, 1.95, 2.1]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
