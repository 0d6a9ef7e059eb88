# Held-out initial states: seeds that no choice of body, k2, speed path or CPG coupling looked at
# (30-47 at constant speed, 10-17 for ramps), on the shipped model. How often each gait appears.
# (Seeds 12-29 / 2-9 were held out until session 7, then used to choose a = -0.4:
#  docs/reproduction.md, section 6, gap 2.)
#   gaitsim sweep studies/held_out_seeds.yaml   -> results/held_out_seeds/ (about 5 min on 2 cores)
base: ../configs/model.yaml
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.23, 1.08, 1.4, 1.6, 1.85, 2.4, 2.7]
      feedback.k2: [0.07]
      seed: [30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47]
  - grid:
      speed: [0.23, 1.08, 1.4, 1.6, 1.85, 2.4, 2.7]
      feedback.k2: [0.0]
      seed: [30, 31, 32, 33, 34, 35]
  - set: {duration: 39}
    grid:
      feedback.k2: [0.07]
      seed: [10, 11, 12, 13, 14, 15, 16, 17]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.14, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.14, hold: 10}
