# Study: a dense speed scan across the trot-gallop boundary with the shipped model (k2 = 0.07).
#   gaitsim sweep studies/trot_gallop_band.yaml && gaitsim classify results/trot_gallop_band
# Looks for a band of steady canters between the trot and the gallops (paper: canters at
# 2.2 m/s, "only over a small range of speeds"). Result in docs/reproduction.md, gaps.
base: ../configs/model.yaml
duration: 20
sweep:
  grid:
    speed: [1.86, 1.88, 1.90, 1.92, 1.94, 1.96, 1.98]
    seed: [0, 1, 2, 3, 4, 5, 6, 7]
