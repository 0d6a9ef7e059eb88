# Gap 6, session 35: is the canters' cell set by how far their body swings once per stride? Across parameter sets the
# canter's in-phase pair reads about 5 mrad more nose-down than the k2 = 0 trot at the same parameters, and the fast
# trot about 2 mrad more nose-up, so the two share only a narrow band of that trot's tilt (studies/basic_tilt.py
# --canters). An external pitch damper (perturbation.pitch_damping, a study probe) halves the canter's once-per-stride
# pitch (session 18); with a steady push to move the tilt (studies/push_fast_band.yaml has the undamped runs), does a
# band open where both sit in their cells? 1 and 2 N m s/rad x pushes 0 / -0.5 / -1 N at five targets 1.48-1.65 m/s,
# k2 = 0.07 at seeds 0-3 and the k2 = 0 control at seed 0. A probe, not a candidate.
#   gaitsim sweep studies/push_damper_band.yaml   -> results/push_damper_band/ (150 episodes, about 5 min on 2 cores)
#   python studies/basic_tilt.py --with-pushes --canters results/push_damper_band
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [1.48, 1.52, 1.55, 1.6, 1.65]
      perturbation.pitch_damping: [1.0, 2.0]
      perturbation.push: [0.0, -0.5, -1.0]
    zip:  # k2 = 0.07 at seeds 0-3, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0]
      seed: [0, 1, 2, 3, 0]
