# tuned_attitude_payload: paper_attitude_payload with the tuned5 gain set (docs/results.md sec. tuned cascade). Everything else as paper_attitude_payload.
# Paper sec. 3.1.2 (Fig. 8): robustness test. Mass 30 -> 15 kg and inertias to the Table 4
# "modify" column (0.42/0.57/0.91 kg*m^2) at 5 s, controller gains unchanged.
name: tuned_attitude_payload
description: "Same as paper_attitude_payload, with the project's tuned5 gains (docs/results.md: one tuning procedure for every controller)"
duration_s: 10.0
mode: attitude
trajectory:
  type: attitude_step
  target_deg: [5.0, 5.0, 5.0]
disturbances:
  - {type: payload_step, start_s: 5.0, mass_kg: 15.0, inertia_kg_m2: [0.42, 0.57, 0.91]}
initial_state:
  position_ned: [0.0, 0.0, -10.0]
  yaw_deg: 0.0
gains: tuned5
seed: 0
windows:
  payload: [5.0, 10.0]
