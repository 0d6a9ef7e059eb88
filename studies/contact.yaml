# Do the gaits depend on the contact model? The same episodes with less friction (ground 0.7,
# so 0.7 foot-ground) and with a soft foot contact (1e5 N/m, 300 N s/m: impacts spread over ~2 ms
# instead of Bullet's rigid contact), which also smooths the foot load the CPG is fed.
#   gaitsim sweep studies/contact.yaml   -> results/contact/ (about 2 min on 2 cores)
# Result in docs/reproduction.md, section 2 (numerical settings and contact).
base: ../configs/model.yaml
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.23, 1.08, 1.6, 1.85, 2.4, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
      physics.ground_friction: [0.7]
  - set: {physics.contact_stiffness: 100000.0, physics.contact_damping: 300.0}
    grid:
      speed: [0.23, 1.08, 1.6, 1.85, 2.4, 2.7]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
