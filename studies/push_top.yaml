# Unusual canter or canter at the top speed: does the lean pick it? (docs/reproduction.md, section 6, gap 3)
# The paper: "whether the R/L-canters or the unusual canters emerged depended on whether the body oscillation
# was leaning forward (unusual canters) or backward (R/L-canters) even at the same speeds". At 2.7 m/s the
# shipped model canters unusually with the body 0.8 deg nose-down; a steady push backward (-) loads the hind
# feet, forward (+) the fore feet, by about 1.9 N per N (studies/push_walk.yaml), nothing else changed.
#   gaitsim sweep studies/push_top.yaml   -> results/push_top/ (54 episodes, about 2 min)
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [2.7]
      perturbation.push: [-6.0, -5.0, -4.0, -3.0, -2.0, -1.0, 0.0, 1.0, 2.0]
      seed: [0, 1, 2, 3, 4, 5]
