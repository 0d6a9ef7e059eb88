# Follow-up of studies/sensitivity.yaml (session 31): where a 10%-off constant lost a gait at the five targets there,
# is it gone or elsewhere? The canters' band is 0.1 m/s wide (1.55-1.65 m/s target on the shipped model), so the
# variants without a canter at 1.55 m/s run 1.48, 1.6 and 1.65 m/s too (seeds 0-3); those without one of the walks
# run seeds 4-7 at 0.23 m/s (the walk's sequence is chosen by the initial state); those without an unusual canter
# seeds 4-7 at 2.7 m/s (the speed path's top: there is no faster point to look at). k2 = 0.07 (or the k2 variant).
#   gaitsim sweep studies/sensitivity_bands.yaml    -> results/sensitivity_bands/ (192 episodes, about 6 min)
#   python studies/sensitivity.py results/sensitivity_bands
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  # cpg.tr=0.04257: no canter at 1.55 m/s
  - grid:
      cpg.tr: [0.04257]
      speed: [1.48, 1.6, 1.65]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  # cpg.tr=0.05203: no canter at 1.55 m/s
  - grid:
      cpg.tr: [0.05203]
      speed: [1.48, 1.6, 1.65]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  # cpg.beta=2.7: no canter at 1.55 m/s
  - grid:
      cpg.beta: [2.7]
      speed: [1.48, 1.6, 1.65]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  # cpg.c=-2.2: no canter at 1.55 m/s
  - grid:
      cpg.c: [-2.2]
      speed: [1.48, 1.6, 1.65]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  # feedback.k1=2.7: no canter at 1.55 m/s
  - grid:
      feedback.k1: [2.7]
      speed: [1.48, 1.6, 1.65]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  # feedback.k1=3.3: no canter at 1.55 m/s
  - grid:
      feedback.k1: [3.3]
      speed: [1.48, 1.6, 1.65]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  # feedback.theta0=-0.2882: no canter at 1.55 m/s
  - grid:
      feedback.theta0: [-0.2882]
      speed: [1.48, 1.6, 1.65]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  # feedback.k2=0.063: no canter at 1.55 m/s
  - grid:
      feedback.k2: [0.063]
      speed: [1.48, 1.6, 1.65]
      seed: [0, 1, 2, 3]
  # pd.stance.hip_kd=0.9: no canter at 1.55 m/s
  - grid:
      pd.stance.hip_kd: [0.9]
      speed: [1.48, 1.6, 1.65]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  # pd.stance.hip_kd=1.1: no canter at 1.55 m/s
  - grid:
      pd.stance.hip_kd: [1.1]
      speed: [1.48, 1.6, 1.65]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  # pd.stance.length_kd=36: no canter at 1.55 m/s
  - grid:
      pd.stance.length_kd: [36]
      speed: [1.48, 1.6, 1.65]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  # cpg.beta=2.7: one walk missing at 0.23 m/s
  - grid:
      cpg.beta: [2.7]
      speed: [0.23]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
  # cpg.a=-0.44: one walk missing at 0.23 m/s
  - grid:
      cpg.a: [-0.44]
      speed: [0.23]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
  # cpg.b=-0.88: one walk missing at 0.23 m/s
  - grid:
      cpg.b: [-0.88]
      speed: [0.23]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
  # feedback.k1=2.7: one walk missing at 0.23 m/s
  - grid:
      feedback.k1: [2.7]
      speed: [0.23]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
  # feedback.theta0=-0.2358: one walk missing at 0.23 m/s
  - grid:
      feedback.theta0: [-0.2358]
      speed: [0.23]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
  # feedback.k2=0.063: one walk missing at 0.23 m/s
  - grid:
      feedback.k2: [0.063]
      speed: [0.23]
      seed: [4, 5, 6, 7]
  # model.geometry.hip_x=0.108: one walk missing at 0.23 m/s
  - grid:
      model.geometry.hip_x: [0.108]
      speed: [0.23]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
  # cpg.tr=0.05203: an unusual canter missing at 2.7 m/s
  - grid:
      cpg.tr: [0.05203]
      speed: [2.7]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
  # cpg.c=-2.2: an unusual canter missing at 2.7 m/s
  - grid:
      cpg.c: [-2.2]
      speed: [2.7]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
  # feedback.k2=0.063: an unusual canter missing at 2.7 m/s
  - grid:
      feedback.k2: [0.063]
      speed: [2.7]
      seed: [4, 5, 6, 7]
  # model.geometry.hip_x=0.132: an unusual canter missing at 2.7 m/s
  - grid:
      model.geometry.hip_x: [0.132]
      speed: [2.7]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
  # pd.swing.hip_kd=1.1: an unusual canter missing at 2.7 m/s
  - grid:
      pd.swing.hip_kd: [1.1]
      speed: [2.7]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
  # pd.swing.hip_target=1.4432: an unusual canter missing at 2.7 m/s
  - grid:
      pd.swing.hip_target: [1.4432]
      speed: [2.7]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
  # pd.swing.hip_kp=8.36: an unusual canter missing at 2.7 m/s
  - grid:
      pd.swing.hip_kp: [8.36]
      speed: [2.7]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
  # pd.stance.hip_kd=0.9: an unusual canter missing at 2.7 m/s
  - grid:
      pd.stance.hip_kd: [0.9]
      speed: [2.7]
      feedback.k2: [0.07]
      seed: [4, 5, 6, 7]
