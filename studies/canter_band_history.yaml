# Study: does the gait in the canter band (1.3-1.48 m/s target) depend on the history? Ramps from a
# gallop down into the band and from a trot up into it, then held (final body, k2 = 0.07).
#   gaitsim sweep studies/canter_band_history.yaml    -> results/canter_band_history/ramps.md
# Result in docs/reproduction.md, section 6 (gap 3).
base: ../configs/model.yaml
report: paper
sweep:
  - set: {duration: 45}
    grid:
      seed: [0, 1, 2, 3]
      speed:
        - {start: 2.14, end: 1.3, accel: 0.05, hold: 5}
        - {start: 2.14, end: 1.4, accel: 0.05, hold: 5}
        - {start: 2.14, end: 1.48, accel: 0.05, hold: 5}
        - {start: 2.14, end: 1.3, accel: 0.14, hold: 5}
        - {start: 2.14, end: 1.4, accel: 0.14, hold: 5}
        - {start: 0.46, end: 1.4, accel: 0.14, hold: 5}
