# Broadband disturbance-rejection training (issue 22, ninth session): position hold at 15 m in a
# 3 m/s crosswind through a train of nine 1-cos gusts (0.8-2.5 s, up to 2.5 m/s, most of them
# vertical or mixed). Why: on the fair comparison's spraying family (Dryden turbulence, never in
# training) the observer law lost its position to the SMC on the vertical axis only (3.3 against
# 1.8 cm, horizontal even or better), and doubling its vertical velocity gain took 3.2 cm to
# 2.7 cm: the training's one vertical hold (train_hover_payload_gust: two payload steps, one
# held updraft) priced activity and never a sequence of vertical gusts, so the studies bought
# activity with vertical stiffness. Not the family's signature: no Dryden model, no payload ramp
# (the test in test_campaign.py keeps both out of training).
name: train_hover_gust_train
description: "Training: hold at 15 m in a 3 m/s east wind through nine 1-cos gusts (0.8-2.5 s, <= 2.5 m/s, mostly vertical)"
duration_s: 14.0
mode: trajectory
trajectory:
  type: hover_hold
disturbances:
  - {type: steady_wind, wind_ned_m_s: [0.0, 3.0, 0.0]}
  - {type: gust_1cos, amplitude_ned_m_s: [0.0, 0.0, -2.0], start_s: 1.5, duration_s: 1.2}
  - {type: gust_1cos, amplitude_ned_m_s: [1.5, 0.0, 1.5], start_s: 2.8, duration_s: 2.0}
  - {type: gust_1cos, amplitude_ned_m_s: [0.0, -1.0, -2.5], start_s: 4.5, duration_s: 0.8}
  - {type: gust_1cos, amplitude_ned_m_s: [0.0, 0.0, 2.0], start_s: 5.6, duration_s: 1.5}
  - {type: gust_1cos, amplitude_ned_m_s: [-2.0, 1.0, 0.0], start_s: 7.0, duration_s: 1.0}
  - {type: gust_1cos, amplitude_ned_m_s: [0.0, 0.0, -1.5], start_s: 8.0, duration_s: 2.5}
  - {type: gust_1cos, amplitude_ned_m_s: [1.0, 1.0, 2.5], start_s: 9.6, duration_s: 1.0}
  - {type: gust_1cos, amplitude_ned_m_s: [0.0, 0.0, -2.5], start_s: 10.8, duration_s: 1.2}
  - {type: gust_1cos, amplitude_ned_m_s: [0.0, -1.5, 1.0], start_s: 12.0, duration_s: 1.5}
initial_state:
  position_ned: [0.0, 0.0, -15.0]
  yaw_deg: 30.0
gains: optuna6r
seed: 0
windows:
  hold: [1.0, end]
