# Held-out initial states: seeds that no choice of body, k2 or speed path looked at (12-29 at
# constant speed, 2-9 for ramps), on the shipped model. How often each gait appears.
#   gaitsim sweep studies/held_out_seeds.yaml   -> results/held_out_seeds/ (about 3 min on 2 cores)
base: ../configs/model.yaml
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.23, 1.08, 1.4, 1.85, 2.4, 2.7]
      feedback.k2: [0.07]
      seed: [12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29]
  - grid:
      speed: [0.23, 1.08, 1.4, 1.85, 2.4, 2.7]
      feedback.k2: [0.0]
      seed: [12, 13, 14, 15, 16, 17]
  - set: {duration: 39}
    grid:
      feedback.k2: [0.07]
      seed: [2, 3, 4, 5, 6, 7, 8, 9]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.14, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.14, hold: 10}
