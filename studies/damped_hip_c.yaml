# cand7c's main job (the model: damped_hip_c_model.yaml; docs/reproduction.md, section 6, gap 2): damped_hip.yaml's
# blocks with the constant speeds extended to the 2.70 m/s point (the ramps still turn at 2.63).
#   gaitsim sweep studies/damped_hip_c.yaml --out results/cand7c
base: damped_hip_c_model.yaml
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.17, 0.28, 0.42, 0.6, 0.82, 1.1, 1.37, 1.7, 2.03, 2.18, 2.25, 2.33, 2.4, 2.5, 2.63, 2.7]
      feedback.k2: [0.0, 0.07]
      seed: [0, 1, 2, 3, 4, 5]
  - grid:
      speed: [0.17, 0.28]
      feedback.k2: [0.0, 0.07]
      initial.pitch: [-0.08, 0.08]
  - grid:
      speed: [2.18, 2.25, 2.33, 2.5, 2.63, 2.7]
      feedback.k2: [0.0, 0.07]
      seed: [6, 7, 8, 9, 10, 11]
  - zip:
      speed: [0.28, 2.25, 2.63]
      perturbation.push: [4.0, -1.0, 1.0]
    grid:
      feedback.k2: [0.0, 0.07]
      seed: [0, 1, 2, 3, 4, 5]
  - set: {duration: 39}
    grid:
      feedback.k2: [0.0, 0.07]
      speed:
        - {start: 0.17, end: 2.63, accel: 0.14, hold: 10}
        - {start: 2.63, end: 0.17, accel: 0.14, hold: 10}
  - set: {duration: 39}
    grid:
      feedback.k2: [0.07]
      seed: [1]
      speed:
        - {start: 0.17, end: 2.63, accel: 0.14, hold: 10}
        - {start: 2.63, end: 0.17, accel: 0.14, hold: 10}
  - set: {duration: 73}
    grid:
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.17, end: 2.63, accel: 0.05, hold: 10}
        - {start: 2.63, end: 0.17, accel: 0.05, hold: 10}
