# Does the second engine's answer depend on its contact softness? The shipped model in MuJoCo
# (physics.engine: mujoco) with the foot contact's time constant (MuJoCo's solref, critically damped)
# at 1 ms (two of the 0.5 ms steps, MuJoCo's floor), the shipped 2 ms, 4 and 8 ms (softer: more sink,
# longer impacts, a smoother load fed to the CPG). Slow walks, the medium trot (and its flight), the
# canter band, the gallops and the top speed; k2 = 0 at 0.23, 1.08 and 2.7 m/s as the mechanism's control.
#   gaitsim sweep studies/mujoco_contact.yaml   -> results/mujoco_contact/ (124 episodes, about 4 min on 2 cores)
#   then read results/mujoco_contact/manifest.csv (gait, steady, measured_speed, flight_fraction) by physics.mujoco_contact_timeconst
# Result in docs/reproduction.md, section 2 (a second engine: MuJoCo).
base: ../configs/model.yaml
report: paper
duration: 20
analysis:
  warmup: 5
physics:
  engine: mujoco
sweep:
  - grid:
      speed: [0.23, 1.08, 1.55, 1.6, 1.85, 2.4, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
      physics.mujoco_contact_timeconst: [0.001, 0.002, 0.004, 0.008]
  - grid:
      speed: [0.23, 1.08, 2.7]
      feedback.k2: [0.0]
      seed: [0]
      physics.mujoco_contact_timeconst: [0.001, 0.002, 0.004, 0.008]
