# The paper's basic model: no leg-loading feedback (k2 = 0). It trots at every speed.
base: model.yaml
name: trot
speed: 1.1
duration: 20
feedback:
  k2: 0.0
