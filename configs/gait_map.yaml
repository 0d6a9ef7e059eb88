# A 500-episode gait map: 25 target speeds x 10 values of k2 x 2 seeds, 20 s each.
#   gaitsim sweep configs/gait_map.yaml      -> results/gait_map/ (fig_gait_map.png, gait_map.md)
# About 6-8 min on 2 cores (docs/sweep.md has the measured time).
base: model.yaml
report: gait_map
duration: 20
sweep:
  grid:
    speed: [0.25, 0.36, 0.47, 0.58, 0.69, 0.8, 0.91, 1.02, 1.13, 1.24, 1.35, 1.46, 1.57, 1.68, 1.79, 1.9, 2.01, 2.12, 2.23, 2.34, 2.45, 2.56, 2.67, 2.78, 2.89]
    feedback.k2: [0.0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07, 0.08, 0.09]
    seed: [0, 1]
