# Gap 7 (the medium trot's flight), session 32: studies/sensitivity_speed_path_bands.yaml found the swing leg 10%
# shorter at every speed_map point (0.105 m to 1.85 m/s) trotting with flight at 1.24 m/s (1.3 m/s target, 4 of 4
# seeds, 0.06 of the stride), where the shipped trot has none; at 1.08 m/s target it walks DS. Where between does it
# trot, and does that trot fly? The shipped model at the same targets for comparison; k2 = 0.07 seeds 0-3, k2 = 0
# seeds 0-1.
#   gaitsim sweep studies/speed_path_swing_flight.yaml   -> results/speed_path_swing_flight/ (60 episodes, about 3 min)
#   read: results/speed_path_swing_flight/manifest.csv (gait, measured_speed, duty_factor, flight_fraction)
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  # the shipped model
  - grid:
      speed: [1.08, 1.15, 1.2, 1.25, 1.3]
    zip:  # k2 = 0.07 at seeds 0, 1, 2, 3, and the k2 = 0 control at seeds 0, 1
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0, 0.0]
      seed: [0, 1, 2, 3, 0, 1]
  # speed_map.swing_length_target x0.9
  - grid:
      speed_map.0.swing_length_target: [0.1053]
      speed_map.1.swing_length_target: [0.1053]
      speed_map.2.swing_length_target: [0.1053]
      speed_map.3.swing_length_target: [0.1053]
      speed_map.4.swing_length_target: [0.1053]
      speed_map.5.swing_length_target: [0.1053]
      speed_map.6.swing_length_target: [0.0954]
      speed_map.7.swing_length_target: [0.0855]
      speed: [1.08, 1.15, 1.2, 1.25, 1.3]
    zip:  # k2 = 0.07 at seeds 0, 1, 2, 3, and the k2 = 0 control at seeds 0, 1
      feedback.k2: [0.07, 0.07, 0.07, 0.07, 0.0, 0.0]
      seed: [0, 1, 2, 3, 0, 1]
