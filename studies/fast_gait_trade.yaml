# The fast gaits' trade (docs/reproduction.md, section 6, gap 5): a probe of the held-out ramps and
# the fast constant speeds only, for settings that end the decelerations in a D-walk (stronger
# coupling a and k2 0.075-0.08) and must keep the acceleration's canter -> gallop.
#   gaitsim sweep studies/fast_gait_trade.yaml --set cpg.a=-0.45 --set feedback.k2=0.08 --out results/trade_X
base: ../configs/model.yaml
report: paper
physics:
  timestep: 0.001          # recorded at 1 ms, the shipped step until session 9 (studies/README.md, the time step)
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [1.6, 1.85, 2.1, 2.4, 2.7]
      feedback.k2: [0.07]
      seed: [30, 31, 32, 33, 34, 35]
  - set: {duration: 39}
    grid:
      feedback.k2: [0.07]
      seed: [10, 11, 12, 13, 14, 15, 16, 17]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.14, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.14, hold: 10}
