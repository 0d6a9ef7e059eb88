# A third fresh set of ramp seeds (26-33), which no choice has looked at: the paper's +-0.14 m/s^2 ramps only,
# for a quick check of a model change on accelerations and decelerations (docs/reproduction.md, gap 5).
#   gaitsim sweep studies/fresh_ramps.yaml   -> results/fresh_ramps/ (16 episodes, about 1 min)
#   the session-9 0.46 m/s point: --set speed_map.1.stance_hip_target=-0.45 --set speed_map.1.stance_hip_kp=5.5
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - set: {duration: 39}
    grid:
      seed: [26, 27, 28, 29, 30, 31, 32, 33]
      speed:
        - {start: 0.23, end: 2.7, accel: 0.14, hold: 10}
        - {start: 2.7, end: 0.23, accel: 0.14, hold: 10}
