# Study: does the tonic input s at the slow end decide the walk type? Constant speeds 0.23-1.08 m/s
# (seeds 0-5) and the paper's decelerations (0.14 m/s^2 seeds 0-3, 0.05 m/s^2 seeds 0-1), k2 = 0.07.
#   gaitsim sweep studies/slow_end_s.yaml   -> results/slow_end_s/ (about 2 min on 2 cores)
# The shipped model with s = 1.45 instead of 1.71 at the slowest speed-map point (1.55 was also run:
# --set speed_map.0.s=1.55).
base: ../configs/model.yaml
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
- set:
    speed_map.0.s: 1.45
  grid:
    speed:
    - 0.23
    - 0.35
    - 0.46
    - 0.74
    - 1.08
    feedback.k2:
    - 0.07
    seed:
    - 0
    - 1
    - 2
    - 3
    - 4
    - 5
- set:
    speed_map.0.s: 1.45
    duration: 39
  grid:
    feedback.k2:
    - 0.07
    seed:
    - 0
    - 1
    - 2
    - 3
    speed:
    - start: 2.7
      end: 0.23
      accel: 0.14
      hold: 10
- set:
    speed_map.0.s: 1.45
    duration: 73
  grid:
    feedback.k2:
    - 0.07
    seed:
    - 0
    - 1
    speed:
    - start: 2.7
      end: 0.23
      accel: 0.05
      hold: 10
