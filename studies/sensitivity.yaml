# Sensitivity of the shipped model (session 31; docs/reproduction.md, section 2, "Sensitivity"): every fixed
# constant of configs/model.yaml that is not a speed parameter, one at a time 10% below and above its value (the
# hips' spacing and the foot friction too), nothing else changed. Five target speeds, one per gait family of the
# main job (0.23 walks, 1.08 trot, 1.55 canters, 1.85 gallops, 2.7 unusual canters), seeds 0-3 with k2 = 0.07 (the
# seeds that give all nine gaits on the shipped model) and seeds 0-1 with k2 = 0 (the control: trots only?).
#   gaitsim sweep studies/sensitivity.yaml        -> results/sensitivity/ (1,090 episodes, about 40 min on 2 cores)
#   python studies/sensitivity.py results/sensitivity
# Each varied key is a grid key of its own blocks, so manifest.csv names it per episode (empty elsewhere).
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  # the shipped model
  - grid:
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # cpg.tr: 0.0473 shipped
  - grid:
      cpg.tr: [0.04257, 0.05203]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      cpg.tr: [0.04257, 0.05203]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # cpg.ta: 0.6 shipped
  - grid:
      cpg.ta: [0.54, 0.66]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      cpg.ta: [0.54, 0.66]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # cpg.beta: 3.0 shipped
  - grid:
      cpg.beta: [2.7, 3.3]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      cpg.beta: [2.7, 3.3]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # cpg.a: -0.4 shipped
  - grid:
      cpg.a: [-0.36, -0.44]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      cpg.a: [-0.36, -0.44]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # cpg.b: -0.8 shipped
  - grid:
      cpg.b: [-0.72, -0.88]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      cpg.b: [-0.72, -0.88]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # cpg.c: -2.0 shipped
  - grid:
      cpg.c: [-1.8, -2.2]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      cpg.c: [-1.8, -2.2]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # feedback.k1: 3.0 shipped
  - grid:
      feedback.k1: [2.7, 3.3]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      feedback.k1: [2.7, 3.3]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # feedback.theta0: -0.262 shipped
  - grid:
      feedback.theta0: [-0.2358, -0.2882]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      feedback.theta0: [-0.2358, -0.2882]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # feedback.k2: 0.07 shipped
  - grid:
      feedback.k2: [0.063, 0.077]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      seed: [0, 1, 2, 3]
  # pd.swing.hip_target: 1.312 shipped
  - grid:
      pd.swing.hip_target: [1.1808, 1.4432]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      pd.swing.hip_target: [1.1808, 1.4432]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # pd.swing.hip_kp: 7.6 shipped
  - grid:
      pd.swing.hip_kp: [6.84, 8.36]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      pd.swing.hip_kp: [6.84, 8.36]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # pd.swing.hip_kd: 1.0 shipped
  - grid:
      pd.swing.hip_kd: [0.9, 1.1]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      pd.swing.hip_kd: [0.9, 1.1]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # pd.stance.hip_kd: 1.0 shipped
  - grid:
      pd.stance.hip_kd: [0.9, 1.1]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      pd.stance.hip_kd: [0.9, 1.1]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # pd.swing.length_kp: 1860 shipped
  - grid:
      pd.swing.length_kp: [1674.0, 2046.0]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      pd.swing.length_kp: [1674.0, 2046.0]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # pd.swing.length_kd: 40 shipped
  - grid:
      pd.swing.length_kd: [36.0, 44.0]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      pd.swing.length_kd: [36.0, 44.0]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # pd.stance.length_kd: 40 shipped
  - grid:
      pd.stance.length_kd: [36.0, 44.0]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      pd.stance.length_kd: [36.0, 44.0]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # physics.foot_friction: 1.0 shipped
  - grid:
      physics.foot_friction: [0.9, 1.1]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      physics.foot_friction: [0.9, 1.1]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
  # model.geometry.hip_x: 0.12 shipped
  - grid:
      model.geometry.hip_x: [0.108, 0.132]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - grid:
      model.geometry.hip_x: [0.108, 0.132]
      speed: [0.23, 1.08, 1.55, 1.85, 2.7]
      feedback.k2: [0.0]
      seed: [0, 1]
