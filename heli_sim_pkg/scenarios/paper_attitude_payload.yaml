# Paper sec. 3.1.2 (Fig. 8): robustness test. Mass 30 -> 15 kg and inertias to the Table 4
# "modify" column (0.42/0.57/0.91 kg*m^2) at 5 s, controller gains unchanged.
name: paper_attitude_payload
description: "Paper 3.1.2: 5 deg attitude step, mass 30->15 kg and Table 4 modify inertias at 5 s"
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
gains: table5
seed: 0
windows:
  payload: [5.0, 10.0]
