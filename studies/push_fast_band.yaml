# Gap 6, session 35: the canters' cell by intervention. Across parameter sets the canters sit in their own 3x3 cells
# only where the k2 = 0 trot at the same parameters is tilted nose-up (studies/basic_tilt.py --canters), and the fast
# trots read level only where it is not; the shipped path's k2 = 0 trots are 2-4 mrad nose-down there. A steady push
# on the torso (+ forward; it tilts the k2 = 0 trot by about 4 mrad per N, studies/push_trot.yaml) moves that tilt
# with nothing else changed: -1.5 to +0.5 N at seven targets through the trot-canter-gallop band, k2 = 0.07 at seeds
# 0-3 and the k2 = 0 control at seed 0. A probe of the lean, not a candidate.
#   gaitsim sweep studies/push_fast_band.yaml   -> results/push_fast_band/ (175 episodes, about 6 min on 2 cores)
#   python studies/basic_tilt.py --with-pushes --canters results/push_fast_band
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [1.3, 1.48, 1.52, 1.55, 1.6, 1.65, 1.85]
      perturbation.push: [-1.5, -1.0, -0.5, 0.0, 0.5]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
