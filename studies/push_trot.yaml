# Section 4, session 34: studies/basic_tilt.py finds, across 117 parameter sets, that the feedback's lag in a trot is
# predicted by the tilt of the same trot without feedback. This is the intervention: the shipped model at three trotting
# speeds with a steady horizontal push on the torso (perturbation.push, N; + forward loads the fore feet), nothing else
# changed, k2 = 0.07 at seeds 0-1 and the k2 = 0 control at seed 0.
#   gaitsim sweep studies/push_trot.yaml   -> results/push_trot/ (63 episodes, about 3 min on 2 cores)
#   python studies/basic_tilt.py --with-pushes results/push_trot
base: ../configs/model.yaml
duration: 20
analysis:
  warmup: 5
sweep:
  - grid:
      speed: [0.74, 1.08, 1.3]
      perturbation.push: [-3.0, -2.0, -1.0, 0.0, 1.0, 2.0, 3.0]
    zip:  # k2 = 0.07 at seeds 0-1, and the k2 = 0 control at seed 0
      feedback.k2: [0.07, 0.07, 0.0]
      seed: [0, 1, 0]
