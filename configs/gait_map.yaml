# A 500-episode gait map: 25 target speeds x 10 values of k2 x 2 seeds, 20 s each.
#   gaitsim sweep configs/gait_map.yaml      -> results/gait_map/ (fig_gait_map.png, gait_map.md)
# About 12-16 min on 2 cores at the 0.5 ms step (docs/sweep.md has the measured time).
base: model.yaml
report: gait_map
duration: 20
sweep:
  grid:
    speed: [0.23, 0.33, 0.44, 0.54, 0.64, 0.74, 0.85, 0.95, 1.05, 1.16, 1.26, 1.36, 1.47, 1.57, 1.67, 1.77, 1.88, 1.98, 2.08, 2.19, 2.29, 2.39, 2.49, 2.6, 2.7]
    feedback.k2: [0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09]
    seed: [0, 1]
