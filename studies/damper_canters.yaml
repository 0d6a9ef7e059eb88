# The external pitch damper on the shipped canters, with files kept (docs/reproduction.md, section 6, gap 6;
# session 18): 1.55 m/s target, k2 = 0.07, seeds 0-5, pitch_damping 0 and 2 N m s/rad (the report leaves the
# damped ones out of its tables; summary.csv lists them). Read with:
#   gaitsim sweep studies/damper_canters.yaml --out results/damper_canters
#   python studies/canter_lean.py unloading results/damper_canters
base: ../configs/model.yaml
report: paper
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [1.55]
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3, 4, 5]
      perturbation.pitch_damping: [0.0, 2.0]
