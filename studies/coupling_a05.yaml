# A candidate, not the shipped model (cand4 of docs/reproduction.md, section 6, gap 2): the shipped
# model with a stronger contralateral inhibition, a = -0.5 instead of the recovered -0.3 (nothing else
# changed; the speed points' k2 = 0 speeds stay within 0.5% of their labels), and the main job's grid
# moved to this candidate's canters (1.55-1.65 m/s target).
#   gaitsim sweep studies/coupling_a05.yaml --out results/cand4   (about 3 min on 2 cores)
base: ../configs/model.yaml
cpg:
  a: -0.5
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
  # constant speeds: the speed_map's calibration points plus 1.3 and 1.55-1.65 m/s, where this
  # candidate's canters live, both models, six initial CPG states
  - grid:
      speed: [0.23, 0.46, 0.74, 1.08, 1.3, 1.48, 1.55, 1.6, 1.65, 1.85, 2.4, 2.7]
      feedback.k2: [0.0, 0.07]
      seed: [0, 1, 2, 3, 4, 5]
  # the initial posture instead of the seed: nose up / nose down at the start, slow speeds
  - grid:
      speed: [0.23, 0.35]
      feedback.k2: [0.0, 0.07]
      initial.pitch: [-0.08, 0.08]
  # more initial CPG states where left/right leads are chosen (canters, gallops)
  - grid:
      speed: [1.55, 1.6, 1.65, 2.4, 2.7]
      feedback.k2: [0.0, 0.07]
      seed: [6, 7, 8, 9, 10, 11]
  # the paper's ramps at +-0.14 m/s^2 (10 s held at the start speed, ~10 s at the end)
  - set: {duration: 39}
    grid:
      feedback.k2: [0.0, 0.07]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.14, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.14, hold: 10}
  # a second initial state, and slower ramps (0.05 m/s^2: the paper saw canters longer when slower)
  - set: {duration: 39}
    grid:
      feedback.k2: [0.07]
      seed: [1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.14, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.14, hold: 10}
  - set: {duration: 73}
    grid:
      feedback.k2: [0.07]
      seed: [0, 1]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.05, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.05, hold: 10}
