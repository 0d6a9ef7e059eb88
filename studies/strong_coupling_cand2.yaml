# A candidate, not the shipped model: stronger CPG couplings (a = -0.7, b = -1.0 instead of the recovered
# -0.3, -0.8), the swing leg shortened to 0.110 m from the 1.85 m/s point, s 1.3 / 1.15 at the two top
# points, and every speed point relabelled with the speed it gives at k2 = 0 (seeds 0-5); the main job's
# grid moved with the canters (docs/reproduction.md, section 6, gap 2).
#   gaitsim sweep studies/strong_coupling_cand2.yaml --out results/cand2   (about 3 min on 2 cores)
base: ../configs/model.yaml
cpg:
  a: -0.7
  b: -1.0
speed_map:
  - {speed: 0.24, stance_hip_target: -0.30, stance_hip_kp: 4.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 0.45, stance_hip_target: -0.45, stance_hip_kp: 5.5,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 0.73, stance_hip_target: -0.60, stance_hip_kp: 7.5,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.07, stance_hip_target: -0.75, stance_hip_kp: 9.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.47, stance_hip_target: -0.90, stance_hip_kp: 11.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.83, stance_hip_target: -1.00, stance_hip_kp: 13.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.110}
  - {speed: 2.28, stance_hip_target: -1.05, stance_hip_kp: 15.0, s: 1.3, stance_length_kp: 2000, swing_length_target: 0.110}
  - {speed: 2.74, stance_hip_target: -1.10, stance_hip_kp: 17.0, s: 1.15, stance_length_kp: 2500, swing_length_target: 0.110}
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
  # constant speeds: the speed_map's calibration points plus 1.2, 1.6, 1.7, 2.1 and 2.4 m/s (the
  # canters of this candidate live at 1.6-1.9 m/s), both models, six initial CPG states
  - grid:
      speed: [0.24, 0.45, 0.73, 1.07, 1.2, 1.47, 1.6, 1.7, 1.83, 2.1, 2.4, 2.74]
      feedback.k2: [0.0, 0.07]
      seed: [0, 1, 2, 3, 4, 5]
  # the initial posture instead of the seed: nose up / nose down at the start, slow speeds
  - grid:
      speed: [0.24, 0.35]
      feedback.k2: [0.0, 0.07]
      initial.pitch: [-0.08, 0.08]
  # more initial CPG states where left/right leads are chosen (canters, gallops)
  - grid:
      speed: [1.7, 1.83, 2.1, 2.4, 2.74]
      feedback.k2: [0.0, 0.07]
      seed: [6, 7, 8, 9, 10, 11]
  # the paper's ramps at +-0.14 m/s^2 (10 s held at the start speed, ~10 s at the end)
  - set: {duration: 39}
    grid:
      feedback.k2: [0.0, 0.07]
      speed:
        - {start: 0.24, end: 2.74, accel: 0.14, hold: 10}
        - {start: 2.74, end: 0.24, accel: 0.14, hold: 10}
  # a second initial state, and slower ramps (0.05 m/s^2: the paper saw canters longer when slower)
  - set: {duration: 39}
    grid:
      feedback.k2: [0.07]
      seed: [1]
      speed:
        - {start: 0.24, end: 2.74, accel: 0.14, hold: 10}
        - {start: 2.74, end: 0.24, accel: 0.14, hold: 10}
  - set: {duration: 73}
    grid:
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.24, end: 2.74, accel: 0.05, hold: 10}
        - {start: 2.74, end: 0.24, accel: 0.05, hold: 10}
