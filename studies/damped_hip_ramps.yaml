# Held-out ramps for cand7c / cand7d (damped_hip_c_model.yaml; docs/reproduction.md, section 6, gap 2): the 0.14 m/s^2
# acceleration and deceleration with seeds 2-9 (the main job's ramps use seeds 0-1). Session 17:
#   gaitsim sweep studies/damped_hip_ramps.yaml --set speed_map.2.s=1.45 --set speed_map.3.s=1.45 --out results/cand7d_ramps
base: damped_hip_c_model.yaml
duration: 39
analysis:
  warmup: 5
sweep:
  - grid:
      feedback.k2: [0.07]
      seed: [2, 3, 4, 5, 6, 7, 8, 9]
      speed:
        - {start: 0.17, end: 2.63, accel: 0.14, hold: 10}
        - {start: 2.63, end: 0.17, accel: 0.14, hold: 10}
