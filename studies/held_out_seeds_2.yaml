# A second set of held-out initial states (seeds 48-65 at constant speed, 18-25 for ramps), run in
# session 8 for the k2 check of docs/reproduction.md, section 6, gap 5; same grid as held_out_seeds.yaml.
#   gaitsim sweep studies/held_out_seeds_2.yaml   -> results/held_out_seeds_2/ (184 episodes, about 5 min)
#   ... --set feedback.k2=0.075 --out results/held_out_seeds_2_k2-0.075      (the k2 > 0 part at 0.075)
base: ../configs/model.yaml
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.23, 1.08, 1.4, 1.6, 1.85, 2.4, 2.7]
      feedback.k2: [0.07]
      seed: [48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63, 64, 65]
  - grid:
      speed: [0.23, 1.08, 1.4, 1.6, 1.85, 2.4, 2.7]
      feedback.k2: [0.0]
      seed: [48, 49, 50, 51, 52, 53]
  - set: {duration: 39}
    grid:
      feedback.k2: [0.07]
      seed: [18, 19, 20, 21, 22, 23, 24, 25]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.14, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.14, hold: 10}
