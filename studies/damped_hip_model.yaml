# A candidate, not the shipped model (cand7 of docs/reproduction.md, section 6, gap 2): the shipped model
# with the stance hip's damping at 0.5 N m s/rad (shipped 1, [supp?]) and a speed path re-tuned for it
# from the planes of studies/damped_hip_path.py (session 17): walks on a soft stance hip, the trots along the
# shallow-target ridge, the canters on a steep target, s falling to 1.25 and the legs to the shipped top's for
# the gallop (s 1.45 there: canters and gallops mixed, 1.25 / 1.35: gallops in 6 of 6 seeds). Each point's speed is the mean speed measured there with k2 = 0 (seed 0).
# Its main job: studies/damped_hip.yaml
base: ../configs/model.yaml
pd:
  stance:
    hip_kd: 0.5
speed_map:
  - {speed: 0.17, stance_hip_target: -0.30,  stance_hip_kp: 2.5,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 0.28, stance_hip_target: -0.30,  stance_hip_kp: 3.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 0.42, stance_hip_target: -0.30,  stance_hip_kp: 4.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 0.60, stance_hip_target: -0.30,  stance_hip_kp: 6.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 0.82, stance_hip_target: -0.45,  stance_hip_kp: 6.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.10, stance_hip_target: -0.60,  stance_hip_kp: 6.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.37, stance_hip_target: -0.60,  stance_hip_kp: 8.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.70, stance_hip_target: -0.60,  stance_hip_kp: 11.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 2.03, stance_hip_target: -0.675, stance_hip_kp: 12.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 2.33, stance_hip_target: -0.90,  stance_hip_kp: 10.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 2.63, stance_hip_target: -0.90,  stance_hip_kp: 10.0, s: 1.25, stance_length_kp: 2500, swing_length_target: 0.095}
