# Study: the walks at 0.25 m/s (12 initial CPG states) and the 1.3-1.85 m/s band (6), for the
# torso centre-of-mass and torso-length studies (studies/README.md). Run it on a variant body:
#   python studies/variant_urdf.py /tmp/com-0.001.urdf com_x=-0.001
#   gaitsim sweep studies/slow_and_canter_band.yaml --set model.urdf=/tmp/com-0.001.urdf \
#       --out results/com-0.001 && gaitsim classify results/com-0.001
base: ../configs/model.yaml
duration: 20
sweep:
  - grid:
      speed: [0.25]
      seed: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
  - grid:
      speed: [1.3, 1.45, 1.56, 1.7, 1.85]
      seed: [0, 1, 2, 3, 4, 5]
