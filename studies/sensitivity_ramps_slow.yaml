# The slower ramps of studies/sensitivity.yaml's variants (session 32): the main job's +-0.05 m/s^2 ramps
# (0.23 <-> 2.7 m/s, 10 s held at the start, 73 s), k2 = 0.07, seeds 0 and 1, for the shipped model and each fixed
# constant x0.9 and x1.1, one at a time: studies/sensitivity_ramps.yaml at the slower rate (the paper: canters last
# longer when the ramp is slower; on the shipped model the 0.05 m/s^2 decelerations canter 16-18 strides, the
# accelerations 4 and 6 before the gallop: docs/reproduction.md, section 3).
#   gaitsim sweep studies/sensitivity_ramps_slow.yaml     -> results/sensitivity_ramps_slow/ (148 episodes, about 16 min)
#   python studies/sensitivity.py results/sensitivity_ramps_slow --ramps
base: ../configs/model.yaml
duration: 73
analysis:
  warmup: 5
sweep:
  # the shipped model
  - grid:
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # cpg.tr: 0.0473 shipped
  - grid:
      cpg.tr: [0.04257, 0.05203]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # cpg.ta: 0.6 shipped
  - grid:
      cpg.ta: [0.54, 0.66]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # cpg.beta: 3.0 shipped
  - grid:
      cpg.beta: [2.7, 3.3]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # cpg.a: -0.4 shipped
  - grid:
      cpg.a: [-0.36, -0.44]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # cpg.b: -0.8 shipped
  - grid:
      cpg.b: [-0.72, -0.88]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # cpg.c: -2.0 shipped
  - grid:
      cpg.c: [-1.8, -2.2]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # feedback.k1: 3.0 shipped
  - grid:
      feedback.k1: [2.7, 3.3]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # feedback.theta0: -0.262 shipped
  - grid:
      feedback.theta0: [-0.2358, -0.2882]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # feedback.k2: 0.07 shipped
  - grid:
      feedback.k2: [0.063, 0.077]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # pd.swing.hip_target: 1.312 shipped
  - grid:
      pd.swing.hip_target: [1.1808, 1.4432]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # pd.swing.hip_kp: 7.6 shipped
  - grid:
      pd.swing.hip_kp: [6.84, 8.36]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # pd.swing.hip_kd: 1.0 shipped
  - grid:
      pd.swing.hip_kd: [0.9, 1.1]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # pd.stance.hip_kd: 1.0 shipped
  - grid:
      pd.stance.hip_kd: [0.9, 1.1]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # pd.swing.length_kp: 1860 shipped
  - grid:
      pd.swing.length_kp: [1674.0, 2046.0]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # pd.swing.length_kd: 40 shipped
  - grid:
      pd.swing.length_kd: [36.0, 44.0]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # pd.stance.length_kd: 40 shipped
  - grid:
      pd.stance.length_kd: [36.0, 44.0]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # physics.foot_friction: 1.0 shipped
  - grid:
      physics.foot_friction: [0.9, 1.1]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
  # model.geometry.hip_x: 0.12 shipped
  - grid:
      model.geometry.hip_x: [0.108, 0.132]
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
