# cand7c's slow end (damped_hip_c_model.yaml; docs/reproduction.md, section 6, gap 2): its decelerations end in an
# LS-walk, the paper's in a DS-walk. s at the 0.42 (and 0.60) m/s points lowered towards the two slowest points' 1.45;
# the 0.14 m/s^2 deceleration (seeds 0-1) and constant speeds at those points (seeds 0-3), k2 = 0.07. Session 17:
#   gaitsim sweep studies/damped_hip_slow.yaml --out results/cand7_slow   (about 1.5 min)
base: damped_hip_c_model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - zip:
      speed_map.2.s: [1.58, 1.45, 1.45]
      speed_map.3.s: [1.71, 1.71, 1.45]
    grid:
      speed: [0.42, 0.6]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - set: {duration: 39}
    zip:
      speed_map.2.s: [1.58, 1.45, 1.45]
      speed_map.3.s: [1.71, 1.71, 1.45]
    grid:
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 2.63, end: 0.17, accel: 0.14, hold: 10}
