# Gaps 3, 4 and 6, session 35: does a gait that a lean makes outlast the lean? The paper ties the choice between the
# R/L-canters and the unusual canters, and between the L- and D-walks, to "the final posture of the previous gait",
# at the same speeds. A steady push makes them here (section 4, lean probes; studies/push_trot_forward.yaml): +2 to
# +2.5 N gives unusual canters at the 1.3-1.4 m/s targets, -1.5 N the L-/R-canters in their own cells at 1.55, +4 N
# the DS-walk in its own cell at 0.35. Here each push acts for the first 10 s only; the episode runs 25 s and is
# classified from 12 s on, 2 s after the release. k2 = 0.07 at seeds 0-3 and the k2 = 0 control at seed 0.
#   gaitsim sweep studies/push_release.yaml   -> results/push_release/ (30 episodes, about 2 min on 2 cores)
#   gaitsim classify results/push_release --timeline   (the gait stride by stride, through the release)
base: ../configs/model.yaml
duration: 25
analysis:
  warmup: 12
sweep:
  - set: &release {perturbation.push_until: 10.0}
    zip: &leans
      speed: [1.3, 1.3, 1.4, 1.4, 1.55, 0.35]
      perturbation.push: [2.0, 2.5, 2.0, 2.5, -1.5, 4.0]
    grid:  # k2 = 0.07, seeds 0-3
      feedback.k2: [0.07]
      seed: [0, 1, 2, 3]
  - set: *release
    zip: *leans
    grid:  # the k2 = 0 control, seed 0
      feedback.k2: [0.0]
      seed: [0]
