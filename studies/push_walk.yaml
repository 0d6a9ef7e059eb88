# Is it the ramp's load shift that picks the walk? (docs/reproduction.md, section 6, gap 5)
# Slowing down at a (m/s^2) loads the fore feet more than the hind ones by about 2 m a h / L (moments about
# the centre of mass; `python studies/inertial_load.py FOLDER` measures it on any ramps), and through
# -k2 * load the more loaded fore legs stay in stance longer: the DS-walk's side. A steady horizontal push F
# at constant speed loads the feet the same way as a deceleration of F / m would (forward push = fore feet
# loaded), with nothing else of the ramp. 7.0 kg x 0.14 m/s^2 = 0.98 N.
#   gaitsim sweep studies/push_walk.yaml   -> results/push_walk/ (108 episodes, about 3 min)
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  # the slowest speed from a standing start, pushed throughout (forward +, backward -), shipped k2
  - grid:
      speed: [0.23]
      perturbation.push: [-1.0, -0.5, 0.0, 0.5, 1.0]
      seed: &seeds12 [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
  # 0.14 m/s^2 decelerations from the gallop (1.85 m/s, ramp 5-16.6 s), pushed during the ramp only, then
  # 7.4 s held at 0.23 m/s without the push: does the walk the push chose outlast it?
  - set: {duration: 24, perturbation.push_from: 5.0, perturbation.push_until: 16.6}
    grid:
      speed: [{start: 1.85, end: 0.23, accel: 0.14, hold: 5}]
      feedback.k2: [0.07]
      perturbation.push: [0.0, 1.0]     # shipped k2 ends LS: twice the deceleration's load shift
      seed: *seeds12
  - set: {duration: 24, perturbation.push_from: 5.0, perturbation.push_until: 16.6}
    grid:
      speed: [{start: 1.85, end: 0.23, accel: 0.14, hold: 5}]
      feedback.k2: [0.08]
      perturbation.push: [0.0, -1.0]    # k2 = 0.08 ends DS: the deceleration's load shift cancelled
      seed: *seeds12
