# What in the swing holds the unusual canters' hind-first split at the top? (The slow walks: walk_coupling.yaml;
# docs/reproduction.md, section 4, "Where the lag is made"; gap 3.) The CPG couplings, contralateral a and
# ipsilateral b, moved one step either way at the top speed, k2 as shipped, seeds 0-5; read with
# `python studies/lag_budget.py results/top_coupling --by cpg.a --by cpg.b`, which names per gait and split pair
# whether the stance (load feedback) or the swing holds the split.
#   gaitsim sweep studies/top_coupling.yaml   -> results/top_coupling/ (54 episodes, about 2 min)
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [2.7]
      cpg.a: [-0.35, -0.4, -0.45]
      cpg.b: [-0.7, -0.8, -0.9]
      seed: [0, 1, 2, 3, 4, 5]
