# cand7's top point (damped_hip_model.yaml, the 2.63 m/s point): s and the stance hip there, seeds 0-5 with
# feedback, seed 0 without (docs/reproduction.md, section 6, gap 2). Session 17:
#   gaitsim sweep studies/damped_hip_top.yaml --out results/cand7_top   (about 1 min)
duration: 20
analysis:
  warmup: 5
base: damped_hip_model.yaml
sweep:
  - grid:
      speed: [2.63]
      speed_map.10.s: [1.45, 1.35, 1.25]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3, 4, 5]
    zip:
      speed_map.10.stance_hip_target: [-0.9, -0.75, -0.825]
      speed_map.10.stance_hip_kp: [10.0, 13.0, 11.5]
  - grid:
      speed: [2.63]
      speed_map.10.s: [1.45, 1.35, 1.25]
      feedback.k2: [0.0]
      seed: [0]
    zip:
      speed_map.10.stance_hip_target: [-0.9, -0.75, -0.825]
      speed_map.10.stance_hip_kp: [10.0, 13.0, 11.5]
