# Gap 3, session 34: in studies/push_trot.yaml a +2 N forward push at the 1.3 m/s target gave two (mixed) U-canter-1s,
# between the trot and the DS pattern. Are unusual canters steady at medium speed when leaning forward, as the paper
# says they lean ("whether the body oscillation was leaning forward (unusual canters) or backward (R/L-canters)")?
# Pushes of 1.5-2.5 N at three targets, k2 = 0.07 seeds 0-3 and the k2 = 0 control at seed 0.
#   gaitsim sweep studies/push_trot_forward.yaml   -> results/push_trot_forward/ (45 episodes, about 2 min on 2 cores)
#   python studies/sensitivity.py results/push_trot_forward
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [1.2, 1.3, 1.4]
      perturbation.push: [1.5, 2.0, 2.5]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
