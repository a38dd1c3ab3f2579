# train_helix_climb_ramp on the second airframe (issue 26): the same file with plant.aircraft
# ardupilot_sitl_heli and the retargeted track6r gains; its payload events are the ALIGN's,
# scaled to this airframe by its file's payload rule (docs/plant.md, "The second airframe").
# Tracking training (issue 22): a right-hand climbing helix (R 8 m, 16 s a turn: 3.1 m/s,
# 1.2 m/s^2 centripetal, climb 1 m/s) while the tank empties fast (1.5 kg/s from 4 s: 30 -> 15 kg
# by 14 s). Curved path at speed with a vertical load change: no figure-8, no turbulence, no
# hover spraying (the fair comparisons' families).
name: train_helix_climb_ramp_ap
description: "Training: climbing right helix R 8 m / 16 s (3.1 m/s), climb 1 m/s, payload ramp 1.5 kg/s from 4 s"
duration_s: 14.0
mode: trajectory
trajectory:
  type: helix
  radius_m: 8.0
  period_s: 16.0
  climb_rate_m_s: 1.0
  direction: right
  ramp_s: 3.0
disturbances:
  - {type: payload_ramp, start_s: 4.0, flow_rate_kg_s: 1.5}
initial_state:
  position_ned: [0.0, 0.0, -10.0]
  yaw_deg: 0.0
gains: track6rap
plant:
  aircraft: ardupilot_sitl_heli   # payload events scaled by its payload rule (4.54/30 of each mass)
seed: 0
windows:
  track: [1.0, end]
