# Gap 6, session 33, after studies/swing_s_alone.yaml: s 2.3 at the 1.48 m/s point alone (the shipped swing leg) put its
# canters (1.64 m/s) in their own 3x3 cells, 4 of 4, where the shipped model's sit in the gallops' cells (0 of 17).
# On seeds no choice looked at (30-41, k2 = 0.07; the k2 = 0 control at seed 30), four targets around that band.
# A probe, not a candidate.
#   gaitsim sweep studies/swing_s_alone_band.yaml   -> results/swing_s_alone_band/ (52 episodes, about 3 min on 2 cores)
#   python studies/sensitivity.py results/swing_s_alone_band --speed
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed_map.4.s: [2.3]
      speed: [1.62, 1.66, 1.7, 1.74]
    zip:  # k2 = 0.07 at seeds 30-41, and the k2 = 0 control at seed 30
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 30]
