# Canter or unusual canter: does the fore-hind load pick it? (docs/reproduction.md, section 6, gap 3)
# The paper: "whether the R/L-canters or the unusual canters emerged depended on whether the body oscillation
# was leaning forward (unusual canters) or backward (R/L-canters)". On the shipped model the canters run at
# 1.5-1.6 m/s with the body level on average (hind-minus-fore load +0.5..+1.7 N), the unusual canters at the
# top leaning forward (0.8 deg nose-down). A steady push loads the fore feet (forward +) or the hind feet
# (backward -) by about 1.9 N per N (studies/push_walk.yaml) with nothing else changed.
#   gaitsim sweep studies/push_canter.yaml   -> results/push_canter/ (168 episodes, about 6 min)
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [1.55, 1.6]
      perturbation.push: [-2.0, -1.5, -1.0, -0.5, 0.0, 1.0, 2.0]
      seed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
