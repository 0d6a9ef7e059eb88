# Do the gaits depend on the contact model? The same episodes with less friction (ground 0.7,
# so 0.7 foot-ground) and with a soft foot contact (1e5 N/m, 300 N s/m: impacts spread over ~2 ms
# instead of Bullet's rigid contact), which also smooths the foot load the CPG is fed; and softer
# still (3e4 N/m, 300 N s/m: about 0.6 mm of static sink, damping ratio about 0.65 for a quarter of
# the body; session 13), where a landing foot rebounds less off the ground.
#   gaitsim sweep studies/contact.yaml   -> results/contact/ (80 episodes, about 3 min on 2 cores)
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
  - set: {physics.contact_stiffness: 30000.0, physics.contact_damping: 300.0}
    grid:
      speed: [0.23, 1.08, 1.5, 1.55, 1.6, 1.85, 2.4, 2.7]   # 1.5, 1.55: where its canters went
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
