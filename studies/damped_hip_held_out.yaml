# Held-out initial states for cand7e (damped_hip_c_model.yaml with the --set's below; docs/reproduction.md, section 6,
# gap 2): the seeds of studies/held_out_seeds.yaml (30-47 with feedback, 30-35 without) at seven of its targets.
# Session 17:
#   gaitsim sweep studies/damped_hip_held_out.yaml --set speed_map.2.s=1.45 --set speed_map.3.s=1.45
#     --set speed_map.8.stance_hip_target=-0.825 --set speed_map.8.stance_hip_kp=11 --out results/cand7e_held_out
base: damped_hip_c_model.yaml
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.17, 1.1, 1.37, 2.25, 2.4, 2.63, 2.7]
      feedback.k2: [0.07]
      seed: [30, 31, 32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47]
  - grid:
      speed: [0.17, 1.1, 1.37, 2.25, 2.4, 2.63, 2.7]
      feedback.k2: [0.0]
      seed: [30, 31, 32, 33, 34, 35]
