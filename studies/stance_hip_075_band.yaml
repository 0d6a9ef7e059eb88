# The canter and gallop band of studies/stance_hip_075_map.yaml (stance hip damped at 0.75 instead of 1 N m s/rad, the
# shipped speed path unchanged; docs/reproduction.md, gap 6, the cand7g point): target speeds 1.3-2.26 m/s, k2 as
# shipped, seeds 0-5; read with
#   gaitsim sweep studies/stance_hip_075_band.yaml   -> results/stance_hip_075_band/ (54 episodes, about 2 min)
#   python studies/lag_budget.py results/stance_hip_075_band --by speed
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
pd:
  stance:
    hip_kd: 0.75
sweep:
  - grid:
      speed: [1.3, 1.4, 1.48, 1.6, 1.7, 1.85, 2.0, 2.1, 2.26]
      seed: [0, 1, 2, 3, 4, 5]
