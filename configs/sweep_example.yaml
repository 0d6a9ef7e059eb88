# An example sweep (docs/sweep.md): 12 episodes of 8 s (k2 = 0 and 0.08).
#   gaitsim sweep configs/sweep_example.yaml --dry-run
#   gaitsim sweep configs/sweep_example.yaml --workers 2      # -> results/sweep_example/
#   gaitsim classify results/sweep_example/
base: trot.yaml            # path relative to this file
duration: 8                # beside base/sweep/report: overrides the base for every episode
analysis:
  warmup: 3
sweep:
  grid: {speed: [0.5, 1.0, 1.5], feedback.k2: [0, 0.08], seed: [0, 1]}
