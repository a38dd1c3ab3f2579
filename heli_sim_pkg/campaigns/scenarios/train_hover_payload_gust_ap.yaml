# train_hover_payload_gust on the second airframe (issue 26): the same file with plant.aircraft
# ardupilot_sitl_heli and the retargeted track6r gains; its payload events are the ALIGN's,
# scaled to this airframe by its file's payload rule (docs/plant.md, "The second airframe").
# Vertical disturbance-rejection training (issue 22): position hold at 10 m through a payload
# drop (30 -> 18 kg at 2 s), a 1-cos updraft with a side gust (ramp shape: it rises in 1.5 s
# and holds: [0, 2, -2.5] m/s from 7 s) and a payload pick-up (18 -> 26 kg at 11 s).
name: train_hover_payload_gust_ap
description: "Training: hold at 10 m, payload 30 -> 18 kg at 2 s, held 1-cos updraft/side gust [0, 2, -2.5] m/s from 7 s, 18 -> 26 kg at 11 s"
duration_s: 14.0
mode: trajectory
trajectory:
  type: hover_hold
disturbances:
  - {type: payload_step, start_s: 2.0, mass_kg: 18.0, inertia_kg_m2: [0.44, 0.59, 0.98]}
  - {type: gust_1cos, amplitude_ned_m_s: [0.0, 2.0, -2.5], start_s: 7.0, duration_s: 1.5, shape: ramp}
  - {type: payload_step, start_s: 11.0, mass_kg: 26.0, inertia_kg_m2: [0.48, 0.66, 1.17]}
initial_state:
  position_ned: [0.0, 0.0, -10.0]
  yaw_deg: 0.0
gains: track6rap
plant:
  aircraft: ardupilot_sitl_heli   # payload events scaled by its payload rule (4.54/30 of each mass)
seed: 0
windows:
  hold: [1.0, end]
