# k2 = 0.08 (the recovered value) with the top of the speed path moved (docs/reproduction.md, section 6,
# gap 5): k2 = 0.08 ends every 0.14 m/s^2 deceleration in the D-walk but 5 of 8 held-out accelerations go
# from the canter into an unusual canter without a gallop. A probe of the held-out ramps (seeds 10-17) and
# the fast constant speeds (seeds 30-35) at the shipped 0.5 ms step, for top-of-path settings that give the
# gallop back on the way up:
#   gaitsim sweep studies/k2_08_top.yaml --set speed_map.6.swing_length_target=0.112 --out results/top08_X
base: ../configs/model.yaml
report: paper
duration: 20
feedback:
  k2: 0.08
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [1.6, 1.85, 2.1, 2.4, 2.7]
      seed: [30, 31, 32, 33, 34, 35]
  - set: {duration: 39}
    grid:
      seed: [10, 11, 12, 13, 14, 15, 16, 17]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.14, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.14, hold: 10}
