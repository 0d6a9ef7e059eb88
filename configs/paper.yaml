# The paper reproduction (the main job):  gaitsim sweep configs/paper.yaml  -> results/paper/
# One fixed model (model.yaml); only the speed parameters change with speed; k2 = 0 is the
# paper's basic model, k2 = 0.07 /N the model with leg-loading feedback (docs/reproduction.md).
base: model.yaml
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
  # constant speeds: the speed_map's calibration points but 2.26, plus 1.3 and 2.4 m/s and 1.55-1.65 m/s,
  # where the canters live ("the canters only emerged over a small range of speeds"), both models, six initial CPG states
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
  # lean probes: a steady horizontal push on the torso (perturbation.push, N; + forward loads the fore
  # feet by about 1.9 N per N), nothing else changed. The paper: the D-walk "when the center of the body
  # oscillation inclined further forwards", R/L-canters when it leans backward, unusual canters forward.
  # One push per speed, picked from the lean studies (studies/push_slow.yaml, push_canter.yaml,
  # push_top.yaml give every push); reported apart (lean.md), never in the model's tables. With
  # k2 = 0 the same leans must trot (the mechanism's control).
  - zip:
      speed: [0.35, 1.55, 2.7]
      perturbation.push: [4.0, -1.0, 1.0]
    grid:
      feedback.k2: [0.0, 0.07]
      seed: [0, 1, 2, 3, 4, 5]
  # the paper's ramps at +-0.14 m/s^2 (10 s held at the start speed, 11-14 s at the end)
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
