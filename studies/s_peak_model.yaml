# Path 4 (session 34; docs/reproduction.md, section 6, gap 6): the shipped model with one more speed-map point, at
# 1.70 m/s between the 1.48 and 1.85 m/s points, where s is 2.0 (1.71 at its neighbours); its stance hip target and gain
# are the shipped path's interpolated at 1.70 m/s, so the label is the k2 = 0 speed (1.692 m/s measured). Not adopted.
# studies/s_peak.yaml and s_peak_2.yaml move this point, s_peak_band.yaml runs it on held-out seeds, s_peak_swing.yaml
# adds path A's longer swing leg; the main job on it:
#   gaitsim sweep configs/paper.yaml --set "$(python studies/s_peak_set.py)" --out results/paper_s_peak
base: ../configs/model.yaml
speed_map:
  - {speed: 0.23, stance_hip_target: -0.30, stance_hip_kp: 4.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 0.46, stance_hip_target: -0.30, stance_hip_kp: 8.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 0.74, stance_hip_target: -0.60, stance_hip_kp: 7.5,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.08, stance_hip_target: -0.75, stance_hip_kp: 9.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.48, stance_hip_target: -0.90, stance_hip_kp: 11.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.70, stance_hip_target: -0.959, stance_hip_kp: 12.19, s: 2.0, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.85, stance_hip_target: -1.00, stance_hip_kp: 13.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 2.26, stance_hip_target: -1.05, stance_hip_kp: 15.0, s: 1.45, stance_length_kp: 2000, swing_length_target: 0.106}
  - {speed: 2.70, stance_hip_target: -1.10, stance_hip_kp: 17.0, s: 1.45, stance_length_kp: 2500, swing_length_target: 0.095}
