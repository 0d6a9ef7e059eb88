# Which walk ends a deceleration, by where it starts: 0.14 m/s^2 down to 0.23 m/s from a trot
# (1.08, 1.48 m/s) and from a gallop (1.85, 2.7 m/s), 5 s held at the start, seeds 0-11, k2 = 0.07; and from a trot at 0.05 m/s^2.
#   gaitsim sweep studies/decel_history.yaml   -> results/decel_history/ (60 episodes, about 5 min)
# Result in docs/reproduction.md, section 6, gap 5.
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - set: {duration: 19}
    grid:
      speed: [{start: 1.08, end: 0.23, accel: 0.14, hold: 5}]
      seed: &seeds12 [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
  - set: {duration: 22}
    grid:
      speed: [{start: 1.48, end: 0.23, accel: 0.14, hold: 5}]
      seed: *seeds12
  - set: {duration: 24}
    grid:
      speed: [{start: 1.85, end: 0.23, accel: 0.14, hold: 5}]
      seed: *seeds12
  - set: {duration: 30}
    grid:
      speed: [{start: 2.7, end: 0.23, accel: 0.14, hold: 5}]
      seed: *seeds12
  # the same from a trot at the slower rate, 0.05 m/s^2 (seeds 0-5)
  - set: {duration: 31}
    grid:
      speed: [{start: 1.08, end: 0.23, accel: 0.05, hold: 5}]
      seed: &seeds6 [0, 1, 2, 3, 4, 5]
  - set: {duration: 39}
    grid:
      speed: [{start: 1.48, end: 0.23, accel: 0.05, hold: 5}]
      seed: *seeds6
