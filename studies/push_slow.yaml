# LS-walk or DS-walk at constant low speed: does the fore-hind load pick it? (docs/reproduction.md,
# section 6, gap 4). The paper: "the D-walk tended to occur when the center of the body oscillation
# inclined further forwards; otherwise, the L-walk would occur". A steady horizontal push on the torso
# loads the fore feet (forward +) or the hind feet (backward -) by about 1.9 N per N (studies/push_walk.yaml),
# nothing else changed; the question is whether a forward lean makes the DS-walk and whether its tilt then
# obeys the tilt rule (the shipped DS-walks run nose-up over their pairs' stance).
#   gaitsim sweep studies/push_slow.yaml   -> results/push_slow/ (96 episodes, about 3 min)
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.23, 0.35]
      perturbation.push: [-1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 3.0, 4.0]
      seed: [0, 1, 2, 3, 4, 5]
