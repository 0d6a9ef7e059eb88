# Study model (not shipped): configs/model.yaml with the tonic input s at the slowest speed-map
# point lowered from 1.71 to 1.45 (edit the first point's `s` for other values; 1.55 was also run).
# Used by studies/slow_end_s.yaml; result in docs/reproduction.md, section 6 (DS-walk rows).
base: ../configs/model.yaml
speed_map:
- speed: 0.23
  stance_hip_target: -0.3
  stance_hip_kp: 4.0
  s: 1.45
  stance_length_kp: 1500
  swing_length_target: 0.117
- speed: 0.46
  stance_hip_target: -0.45
  stance_hip_kp: 5.5
  s: 1.71
  stance_length_kp: 1500
  swing_length_target: 0.117
- speed: 0.74
  stance_hip_target: -0.6
  stance_hip_kp: 7.5
  s: 1.71
  stance_length_kp: 1500
  swing_length_target: 0.117
- speed: 1.08
  stance_hip_target: -0.75
  stance_hip_kp: 9.0
  s: 1.71
  stance_length_kp: 1500
  swing_length_target: 0.117
- speed: 1.48
  stance_hip_target: -0.9
  stance_hip_kp: 11.0
  s: 1.71
  stance_length_kp: 1500
  swing_length_target: 0.117
- speed: 1.85
  stance_hip_target: -1.0
  stance_hip_kp: 13.0
  s: 1.71
  stance_length_kp: 1500
  swing_length_target: 0.117
- speed: 2.26
  stance_hip_target: -1.05
  stance_hip_kp: 15.0
  s: 1.45
  stance_length_kp: 2000
  swing_length_target: 0.106
- speed: 2.7
  stance_hip_target: -1.1
  stance_hip_kp: 17.0
  s: 1.45
  stance_length_kp: 2500
  swing_length_target: 0.095
