# The stance leg as a compression spring (session 29; docs/reproduction.md, gap 7): the paper's knee "worked as a
# passive compression spring in the stance phase". The shipped stance leg is a PD spring-damper that also pulls:
# late in the stance, with the foot still on the ground, its force is negative in 71% of the samples where it is
# (1.08 m/s, k2 = 0.07). Three variants, nothing else changed:
#   push only: the stance knee force clipped at 0 N (pd.stance_push_only), the slider free to its 0.25 m travel;
#   push only + stop: clipped, and the slider's travel ends at the stance length (0.06 + 0.13 = 0.19 m), the
#     spring's free length, as a compression spring's seat would;
#   stop only: the shipped PD with that stop.
#   gaitsim sweep studies/stance_push_only.yaml     -> results/stance_push_only/ (90 episodes, about 7 min)
#   python studies/scorecard.py results/paper results/stance_push_only
base: ../configs/model.yaml
report: paper
analysis:
  warmup: 5
sweep:
  - zip:
      pd.stance_push_only: [true, true, false]
      model.geometry.knee_travel: [0.25, 0.13, 0.13]
    grid:
      speed: [0.23, 1.08, 1.3, 1.55, 2.7]
      feedback.k2: [0.0, 0.07]
      seed: [0, 1, 2]
