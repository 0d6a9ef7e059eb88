# Between the canter band and the top: does a lean pick R/L-canter (backward) or unusual canter (forward)
# at the same speed, as the paper says ("even at the same speeds")? (docs/reproduction.md, section 6, gap 3)
# Unperturbed the model gallops at 1.85-2.4 m/s. A steady push loads the fore feet (forward +) or the hind
# feet (backward -) by about 1.9 N per N (studies/push_walk.yaml), nothing else changed.
#   gaitsim sweep studies/push_mid.yaml   -> results/push_mid/ (124 episodes, about 4.5 min)
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [1.85, 2.1, 2.4]
      perturbation.push: [-3.0, -2.0, -1.0, 0.0, 1.0, 2.0]
      seed: [0, 1, 2, 3, 4, 5]
  # 2.55 m/s: the lean both ways at one set of speed parameters
  - grid:
      speed: [2.55]
      perturbation.push: [-4.0, -3.0, 2.0, 3.0]
      seed: [0, 1, 2, 3]
