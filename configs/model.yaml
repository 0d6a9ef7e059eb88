# The gaitsim quadruped model: one fixed parameter set for every speed and every gait.
# Only the speed parameters (speed_map) change with the target speed, identically for all
# legs; k2 is one value for all speeds. Other configs state only what differs (base: model.yaml).
# Values marked [supp?] are the recovered Supplementary values (shared/reference/model-notes.md);
# everything else is our choice, explained in docs/modelling-choices.md.
name: model
speed: 1.1                 # m/s, selects the speed parameters (not a commanded velocity)
duration: 20               # s
seed: 0                    # sets the initial CPG state
model:
  urdf: null               # the bundled body, urdf/quadruped/quadruped.urdf (= Geometry()); a variant body:
                           # --set model.geometry.hip_x=0.15 (any Geometry field; docs/config.md)
cpg:                       # Matsuoka half-centres [supp?]
  tr: 0.0473
  ta: 0.6
  s: 1.71
  beta: 3.0
  a: -0.4                  # recovered -0.3 [supp?]; -0.4 holds the canters and unusual canters
                           # (docs/modelling-choices.md, CPG; docs/reproduction.md, section 6)
  b: -0.8
  c: -2.0
  init_noise: 0.5
feedback:
  k1: 3.0                  # [supp?] hip-angle feedback
  k2: 0.07                 # leg-loading feedback, 1/N (recovered 0.08; docs/modelling-choices.md)
  theta0: -0.262           # [supp?]
  hip_reference: torso
  load_filter_tau: 0.0     # raw contact normal force, as the paper's tactile sensor
pd:
  swing:                   # hip gains/targets [supp?]; lengths = 60 mm fixed leg + [supp?] slider
    hip_target: 1.312
    hip_kp: 7.6
    hip_kd: 1.0
    length_target: 0.117
    length_kp: 1860
    length_kd: 40
  stance:
    hip_target: -0.438
    hip_kp: 8.13
    hip_kd: 1.0
    length_target: 0.190
    length_kp: 1500         # recovered 1970 [supp?]; a speed parameter: the speed_map sets it (1500 up to 1.85 m/s)
    length_kd: 40
# Speed parameters (our speed path; docs/modelling-choices.md): each point's `speed` is the mean
# speed measured there with k2 = 0. Five of the paper's seven speed parameters vary with speed:
# the stance hip target and gain set the speed; above 1.85 m/s the tonic input s falls, the stance
# leg stiffens and the swing leg shortens (docs/reproduction.md, section 6: with s = 1.71 and
# 1500 N/m held to the top, the gallop gave way to canters and trots above 2.1 m/s). cpg.tr and
# pd.swing.length_kp keep the values above at every speed. A point's values shadow cpg.s,
# pd.stance.hip_target, pd.stance.hip_kp, pd.stance.length_kp and pd.swing.length_target.
# The 0.46 m/s point (since session 10; -0.45 rad / 5.5 N m/rad before, the same k2 = 0 speed) runs the
# slow trot with its feet's load level instead of hind-heavy, so the decelerations end in the paper's
# D-walk (docs/reproduction.md, section 6, gap 5; docs/modelling-choices.md, speed parameters).
speed_map:
  - {speed: 0.23, stance_hip_target: -0.30, stance_hip_kp: 4.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 0.46, stance_hip_target: -0.30, stance_hip_kp: 8.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 0.74, stance_hip_target: -0.60, stance_hip_kp: 7.5,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.08, stance_hip_target: -0.75, stance_hip_kp: 9.0,  s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.48, stance_hip_target: -0.90, stance_hip_kp: 11.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 1.85, stance_hip_target: -1.00, stance_hip_kp: 13.0, s: 1.71, stance_length_kp: 1500, swing_length_target: 0.117}
  - {speed: 2.26, stance_hip_target: -1.05, stance_hip_kp: 15.0, s: 1.45, stance_length_kp: 2000, swing_length_target: 0.106}
  - {speed: 2.70, stance_hip_target: -1.10, stance_hip_kp: 17.0, s: 1.45, stance_length_kp: 2500, swing_length_target: 0.095}
physics:
  timestep: 0.0005           # s; 1 ms (before session 9) under-resolves the canter band: most seeds trot there
                           # at 1 ms and canter at 0.5 and 0.25 ms (docs/modelling-choices.md, time step)
  solver_iterations: 50
  gravity: 9.81
  ground_friction: 1.0
  foot_friction: 1.0
  record_rate: 500
initial:
  vx: 0.0                  # standing start (null = start at the target speed: more falls, measured)
  startup: 3.0             # s: speed parameters blend in from the slowest point (a standing start at
                           # high-speed gains tipped 8% of episodes over in the first 1.5 s; 2 s still
                           # let 3 of 162 starts at the top speed fall on this body)
  pitch: 0.0
  hip: 0.0
termination:
  min_height: 0.03
  max_pitch: 0.8
analysis:
  warmup: 5.0
  level_threshold: 0.05
  tilt_threshold: 0.005
  late_stance: 1.0
  steady_strides: 10
