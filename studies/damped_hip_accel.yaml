# cand7d's accelerations (damped_hip_c_model.yaml with s 1.45 at its four slowest points; docs/reproduction.md,
# section 6, gap 2): 6 of its 10 accelerations at 0.14 m/s^2 trot to the top of the ramp and skip the canter. The
# 2.03 m/s point moved from the trot ridge (-0.675 rad / 12 N m/rad) towards the canters' hip; held-out ramp seeds
# 2-9 and constant speeds at 2.03 / 2.18 m/s target (seeds 0-5), k2 = 0.07. Session 17:
#   gaitsim sweep studies/damped_hip_accel.yaml --set speed_map.2.s=1.45 --set speed_map.3.s=1.45 --out results/cand7d_accel
base: damped_hip_c_model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - zip:
      speed_map.8.stance_hip_target: [-0.75, -0.825]
      speed_map.8.stance_hip_kp: [12.0, 11.0]
    grid:
      speed: [2.03, 2.18]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3, 4, 5]
  - set: {duration: 39}
    zip:
      speed_map.8.stance_hip_target: [-0.75, -0.825]
      speed_map.8.stance_hip_kp: [12.0, 11.0]
    grid:
      feedback.k2: [0.07]
      seed: [2, 3, 4, 5, 6, 7, 8, 9]
      speed:
        - {start: 0.17, end: 2.63, accel: 0.14, hold: 10}
