# train_helix_descend_gust on the second airframe (issue 26): the same file with plant.aircraft
# ardupilot_sitl_heli and the retargeted track6r gains; its payload events are the ALIGN's,
# scaled to this airframe by its file's payload rule (docs/plant.md, "The second airframe").
# Tracking training (issue 22): a left-hand descending helix with a vertical wave (R 15 m, 24 s a
# turn: 3.9 m/s; descent 0.5 m/s +- 0.52 m/s from the 2 m wave) through a 1-cos gust of 3 m/s
# horizontal and a 2 m/s downdraft at 6 s (2 s long).
name: train_helix_descend_gust_ap
description: "Training: descending left helix R 15 m / 24 s (3.9 m/s) with a 2 m vertical wave, 1-cos gust [3, 0, 2] m/s at 6 s"
duration_s: 14.0
mode: trajectory
trajectory:
  type: helix
  radius_m: 15.0
  period_s: 24.0
  climb_rate_m_s: -0.5
  vertical_amplitude_m: 2.0
  direction: left
  ramp_s: 3.0
disturbances:
  - {type: gust_1cos, amplitude_ned_m_s: [3.0, 0.0, 2.0], start_s: 6.0, duration_s: 2.0, shape: full}
initial_state:
  position_ned: [0.0, 0.0, -15.0]
  yaw_deg: 0.0
gains: track6rap
plant:
  aircraft: ardupilot_sitl_heli   # payload events scaled by its payload rule (4.54/30 of each mass)
seed: 0
windows:
  track: [1.0, end]
