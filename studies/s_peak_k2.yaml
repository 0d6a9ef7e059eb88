# Gap 6, session 34: path 4's trots at 1.55-1.61 m/s lean over one pair and split it the rule's way, but by 0.031-0.047
# of a stride, short of the 0.05 that names a canter (docs/reproduction.md, section 6, gap 6, last point). Does a
# stronger load feedback, towards the recovered 0.08 /N, finish those splits into canters in their own cells? Path 4
# (studies/s_peak_model.yaml) with k2 0.075 and 0.08, seeds 0-3, the ten targets of studies/s_peak.yaml (its k2 = 0
# control is the same). A probe, not a candidate.
#   gaitsim sweep studies/s_peak_k2.yaml   -> results/s_peak_k2/ (80 episodes, about 3.5 min on 2 cores)
#   python studies/sensitivity.py results/s_peak_k2
base: s_peak_model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      feedback.k2: [0.075, 0.08]
      speed: [1.3, 1.48, 1.52, 1.55, 1.6, 1.65, 1.7, 1.78, 1.85, 2.0]
      seed: [0, 1, 2, 3]
