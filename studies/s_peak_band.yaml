# Gap 6, session 34: path 4 (studies/s_peak_model.yaml: a speed-map point at 1.70 m/s with s 2.0) put its 1.64 m/s
# canters in their own 3x3 cells on seeds 0-3 (studies/s_peak.yaml). On seeds no choice looked at (30-41, k2 = 0.07; the
# k2 = 0 control at seed 30), three targets around that band. A probe, not a candidate.
#   gaitsim sweep studies/s_peak_band.yaml   -> results/s_peak_band/ (39 episodes, about 2 min on 2 cores)
#   python studies/sensitivity.py results/s_peak_band --speed
base: s_peak_model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [1.66, 1.7, 1.74]
    zip:  # k2 = 0.07 at seeds 30-41, and the k2 = 0 control at seed 30
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 30]
