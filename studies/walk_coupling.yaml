# What in the swing holds the slow walks' hind-first (DS) split? (docs/reproduction.md, section 4, "Where the lag
# is made"; gap 4). The CPG couplings, contralateral a and ipsilateral b, moved one step either way at the slowest
# speed, k2 as shipped, seeds 0-5; read with
# `python studies/lag_budget.py results/walk_coupling --by cpg.a --by cpg.b`, which names per gait and split pair
# whether the stance (load feedback) or the swing holds the split.
#   gaitsim sweep studies/walk_coupling.yaml   -> results/walk_coupling/ (54 episodes, about 2 min)
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.23]
      cpg.a: [-0.35, -0.4, -0.45]
      cpg.b: [-0.7, -0.8, -0.9]
      seed: [0, 1, 2, 3, 4, 5]
