# The main job's lean probes on initial states that chose nothing (docs/reproduction.md, section 4).
# The pushes (0.35 m/s +4 N, 1.55 m/s -1 N, 2.7 m/s +1 N) were picked from the lean studies on seeds
# 0-11 (studies/push_slow.yaml, push_canter.yaml, push_top.yaml); here seeds 30-47 with load feedback and
# 30-35 without (the control: a leaned body must still trot with k2 = 0).
#   gaitsim sweep studies/lean_held_out.yaml   -> results/lean_held_out/ (72 episodes, about 2.5 min)
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - zip:
      speed: [0.35, 1.55, 2.7]
      perturbation.push: [4.0, -1.0, 1.0]
    grid:
      feedback.k2: [0.07]
      seed: [30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47]
  - zip:
      speed: [0.35, 1.55, 2.7]
      perturbation.push: [4.0, -1.0, 1.0]
    grid:
      feedback.k2: [0.0]
      seed: [30, 31, 32, 33, 34, 35]
