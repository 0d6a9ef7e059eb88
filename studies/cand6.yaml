# A candidate, not the shipped model (cand6 of docs/reproduction.md, section 6, gap 5): the shipped
# model with a = -0.45 (shipped -0.4, recovered -0.3), k2 = 0.08 /N (shipped 0.07, recovered 0.08),
# and a gentler top of the speed path (the swing leg kept at 0.117 m and s falling to 1.15 / 1.0
# instead of 1.45 at the 2.26 / 2.7 m/s points: with the stronger coupling the shipped top trots or
# splits into unusual canters on the accelerations). The main job's grid with k2 = 0.08.
# Chosen on studies/fast_gait_trade.yaml (ramp seeds 10-17, seeds 30-35); confirm on
# studies/held_out_seeds_2.yaml with the same values.
#   gaitsim sweep studies/cand6.yaml --out results/cand6   (about 3.5 min on 2 cores)
base: ../configs/model.yaml
cpg:
  a: -0.45
feedback:
  k2: 0.08
speed_map:
  - {speed: 0.23, stance_hip_target: -0.30, stance_hip_kp: 4.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 0.46, stance_hip_target: -0.45, stance_hip_kp: 5.5,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 0.74, stance_hip_target: -0.60, stance_hip_kp: 7.5,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.08, stance_hip_target: -0.75, stance_hip_kp: 9.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.48, stance_hip_target: -0.90, stance_hip_kp: 11.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.85, stance_hip_target: -1.00, stance_hip_kp: 13.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 2.26, stance_hip_target: -1.05, stance_hip_kp: 15.0, s: 1.15, stance_length_kp: 2000, swing_length_target: 0.117}
  - {speed: 2.70, stance_hip_target: -1.10, stance_hip_kp: 17.0, s: 1.00, stance_length_kp: 2500, swing_length_target: 0.117}
report: paper
physics:
  timestep: 0.001          # recorded at 1 ms, the shipped step until session 9 (studies/README.md, the time step)
duration: 20
analysis:
  warmup: 5
sweep:
  # constant speeds: the speed_map's calibration points plus 1.3 and 1.55-1.65 m/s, where the canters
  # live ("the canters only emerged over a small range of speeds"), both models, six initial CPG states
  - grid:
      speed: [0.23, 0.46, 0.74, 1.08, 1.3, 1.48, 1.55, 1.6, 1.65, 1.85, 2.4, 2.7]
      feedback.k2: [0.0, 0.08]
      seed: [0, 1, 2, 3, 4, 5]
  # the initial posture instead of the seed: nose up / nose down at the start, slow speeds
  - grid:
      speed: [0.23, 0.35]
      feedback.k2: [0.0, 0.08]
      initial.pitch: [-0.08, 0.08]
  # more initial CPG states where left/right leads are chosen (canters, gallops)
  - grid:
      speed: [1.55, 1.6, 1.65, 2.4, 2.7]
      feedback.k2: [0.0, 0.08]
      seed: [6, 7, 8, 9, 10, 11]
  # the paper's ramps at +-0.14 m/s^2 (10 s held at the start speed, ~10 s at the end)
  - set: {duration: 39}
    grid:
      feedback.k2: [0.0, 0.08]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.14, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.14, hold: 10}
  # a second initial state, and slower ramps (0.05 m/s^2: the paper saw canters longer when slower)
  - set: {duration: 39}
    grid:
      feedback.k2: [0.08]
      seed: [1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.14, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.14, hold: 10}
  - set: {duration: 73}
    grid:
      feedback.k2: [0.08]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
