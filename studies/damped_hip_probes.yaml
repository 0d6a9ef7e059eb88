# Probes of cand7 (damped_hip_model.yaml; docs/reproduction.md, section 6, gap 2), session 17:
#   gaitsim sweep studies/damped_hip_probes.yaml --out results/cand7_probes   (about 2.5 min)
base: damped_hip_model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  # held-out initial states at the canter and gallop speeds
  - grid:
      speed: [2.18, 2.25, 2.33, 2.5, 2.63]
      feedback.k2: [0.07]
      seed: [12, 13, 14, 15, 16, 17]
  # a forward lean at the canter speeds (the paper: unusual canters when the body leans forward)
  - grid:
      speed: [2.25, 2.33]
      perturbation.push: [0.5, 1.0, 2.0]
      feedback.k2: [0.07]
      seed: [0, 1, 2]
  # a lower tonic input at the two slowest points (the DS-walk: none unperturbed at s = 1.71)
  - grid:
      speed: [0.17, 0.28]
      feedback.k2: [0.07]
      seed: [0, 1, 2]
    zip:
      speed_map.0.s: [1.45, 1.25]
      speed_map.1.s: [1.45, 1.25]
