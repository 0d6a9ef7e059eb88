# Study (gap 3, session 24): do the unusual canters hold below the top when the body comes from them?
# The paper ties them to "the final posture of the previous gait". Ramps from the top (2.7 m/s target, held
# 8 s: an unusual canter in 11 of 12 seeds there) down at 0.14 m/s^2 to 2.0-2.5 m/s, then held to 30 s, where a
# standing start gallops (the main job: 2.4 m/s target, 12 of 12); k2 = 0 as the control.
#   gaitsim sweep studies/top_history.yaml    -> results/top_history/ramps.md (36 ramps, about 3 min)
# Result in docs/reproduction.md, section 6 (gap 3).
base: ../configs/model.yaml
report: paper
duration: 30
sweep:
  - grid:
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3, 4, 5]
      speed:
        - {start: 2.7, end: 2.5, accel: 0.14, hold: 8}
        - {start: 2.7, end: 2.4, accel: 0.14, hold: 8}
        - {start: 2.7, end: 2.3, accel: 0.14, hold: 8}
        - {start: 2.7, end: 2.2, accel: 0.14, hold: 8}
        - {start: 2.7, end: 2.0, accel: 0.14, hold: 8}
  - grid:
      feedback.k2: [0.0]
      seed: [0]
      speed:
        - {start: 2.7, end: 2.5, accel: 0.14, hold: 8}
        - {start: 2.7, end: 2.4, accel: 0.14, hold: 8}
        - {start: 2.7, end: 2.3, accel: 0.14, hold: 8}
        - {start: 2.7, end: 2.2, accel: 0.14, hold: 8}
        - {start: 2.7, end: 2.0, accel: 0.14, hold: 8}
        - {start: 2.7, end: 1.85, accel: 0.14, hold: 8}
