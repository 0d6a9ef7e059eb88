# cand7c (docs/reproduction.md, section 6, gap 2): cand7b (damped_hip_model.yaml with s 1.45 at its two slowest
# points) plus a point above its top where the swing leg stiffens (pd.swing.length_kp, one of the paper's seven speed
# parameters: 1860 N/m at every other point, 3000 there), where cand7's gallop gives way to unusual canters
# (studies/damped_hip_path.py's planes; session 17). Each point's speed is the mean speed measured there with k2 = 0.
# Its main job: studies/damped_hip_c.yaml
base: damped_hip_model.yaml
speed_map:
  - {speed: 0.17, stance_hip_target: -0.30,  stance_hip_kp: 2.5,  s: 1.45, stance_length_kp: 1500, swing_length_target: 0.117, swing_length_kp: 1860}
  - {speed: 0.28, stance_hip_target: -0.30,  stance_hip_kp: 3.0,  s: 1.45, stance_length_kp: 1500, swing_length_target: 0.117, swing_length_kp: 1860}
  - {speed: 0.42, stance_hip_target: -0.30,  stance_hip_kp: 4.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117, swing_length_kp: 1860}
  - {speed: 0.60, stance_hip_target: -0.30,  stance_hip_kp: 6.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117, swing_length_kp: 1860}
  - {speed: 0.82, stance_hip_target: -0.45,  stance_hip_kp: 6.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117, swing_length_kp: 1860}
  - {speed: 1.10, stance_hip_target: -0.60,  stance_hip_kp: 6.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117, swing_length_kp: 1860}
  - {speed: 1.37, stance_hip_target: -0.60,  stance_hip_kp: 8.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117, swing_length_kp: 1860}
  - {speed: 1.70, stance_hip_target: -0.60,  stance_hip_kp: 11.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117, swing_length_kp: 1860}
  - {speed: 2.03, stance_hip_target: -0.675, stance_hip_kp: 12.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117, swing_length_kp: 1860}
  - {speed: 2.33, stance_hip_target: -0.90,  stance_hip_kp: 10.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117, swing_length_kp: 1860}
  - {speed: 2.63, stance_hip_target: -0.90,  stance_hip_kp: 10.0, s: 1.25, stance_length_kp: 2500, swing_length_target: 0.095, swing_length_kp: 1860}
  - {speed: 2.70, stance_hip_target: -0.75,  stance_hip_kp: 13.0, s: 1.25, stance_length_kp: 2500, swing_length_target: 0.095, swing_length_kp: 3000}
