# Gain-set recipes and study lists of scripts/tune_study.py (issue 24: its constants as data).
# Loaded and validated by heli_sim_pkg.campaign.recipes.load_recipes (a bad field: RecipeError
# "<file>: <field>: <reason>"); the derivation (the tuning procedure of docs/results.md, "Tuning
# procedure") is code: heli_sim_pkg.campaign.recipes.make_tuned. Every number here is a float
# (an integer is read as one). `scripts/tune_study.py make-gains` must regenerate the shipped
# gains_tuned{6,5,6r,5r}_{smc,feso_smc,smc_bl}.yaml from this file byte for byte
# (heli_sim_pkg/test/test_recipes.py).

# unit choices (b0 only scales u, since every output map is K = b0 / b_real): Table 6 FESO-SMC b0
b0:
  attitude: [1.15, 0.32, 0.65]
  velocity: [7.21, 9.35, 1.27]
  position: [2.41, 0.79, 0.92]
# fal's linear-zone half-width per channel (the observer's beta2, beta3 are scaled into it; the
# fuzzy tuner's e_scale = zeta, de_scale = 100 zeta / s)
zeta:
  attitude: [0.005, 0.01, 0.01]
  velocity: [0.01, 0.01, 0.01]
  position: [0.01, 0.01, 0.01]
# The procedure's parameters (make_tuned's defaults; a gain set's `params` replace some).
# d_*: disturbance bound D per channel (x3 units) for the SMC's dL = -D, dU = +D: D = max |x3_hat|
# of the ESO-SMC run of the same set on paper_figure8 (60 s), rounded up to 2 significant digits
# (measured: attitude 34.66/25.25/29.16 rad/s^2, position 0.027/0.063/0.21 m/s^2, velocity
# 2.669/6.357/14.10 m/s^3).
base:
  omega_att: 50.0          # attitude bandwidth (rad/s); velocity omega_att/sigma, position /sigma^2
  sigma: 5.0               # bandwidth-separation factor between cascade loops
  k_ratio: 2.0             # k = k_ratio * omega
  eps_ratio: 0.01          # epsilon = eps_ratio * k
  rho_obs: 1.0             # observer poles all at -rho_obs * k (Han's bandwidth rule)
  d_attitude: [35.0, 26.0, 30.0]
  d_velocity: [2.7, 6.4, 15.0]
  d_position: [0.027, 0.064, 0.21]
  tilt_rate_max: 1.0       # rad/s: the velocity loop's u limit (x g / b0)
  accel_max: [3.0, 3.0, 2.0]   # m/s^2: the position loop's u limit (/ b0)
  collective_rate_max: 0.5     # rad/s: the velocity loop's z u limit (/ K_col)
# The generated sets, in the order make-gains writes them. attitude_only: the 5-sets (attitude
# loop only; the position node keeps its collective trim). The realistic sets tuned6r / tuned5r
# (docs/results.md, "Base gains for the realistic profile"): the same procedure with the attitude
# bandwidth lowered to where the realistic profile's lags cost about 40 deg of phase: at omega =
# 10 rad/s the 0.05 s rotor lag costs atan(0.5) = 26.6 deg, the 13.3 ms swashplate servo
# atan(0.133) = 7.6 deg, the 5 ms command delay and the ~5 ms of the 40 Hz gyro filter 2 * 0.05
# rad = 5.7 deg: 39.9 deg. At the ideal sets' 50 rad/s the same lags cost 68 + 34 + 29 = 131 deg:
# no loop closes there on that aircraft.
gain_sets:
  - {name: tuned6, attitude_only: false, params: {}}
  - {name: tuned5, attitude_only: true, params: {}}
  - {name: tuned6r, attitude_only: false, params: {omega_att: 10.0}}
  - {name: tuned5r, attitude_only: true, params: {omega_att: 10.0}}
# the loop rates of the smc_bl boundary-layer rule (phi = (eps + (dU - dL)/2) / (0.2 f_s)): the
# shipped rates
loop_rate_hz: {attitude: 200.0, position: 100.0, velocity: 100.0}
# issue 22's targets (`tune_study.py verdict`): position families: paired median error ratio
# <= ratio, its CI upper end <= ci_high, effort ratio <= effort_ratio; attitude families: ratio
verdict_targets:
  position: {ratio: 1.0, ci_high: 1.2, effort_ratio: 0.6}
  attitude: {ratio: 0.7}
# `tune_study.py tau`: the flapping-lag sweep (docs/results.md sec. 4)
tau:
  scenario: paper_attitude_gust
  taus: [0.005, 0.01, 0.02, 0.035, 0.05]
  controllers: [smc, eso_smc, feso_smc]
# `tune_study.py tuner` (docs/results.md sec. 6): the tuned5 set with one change per variant.
# params: make_tuned parameters; fuzzy: the FESO tuner's changes (error: the tuner's error
# signal; delta_ratio: the steps delta_beta_j_scale = ratio * beta_j; e_scale_ratio: e_scale =
# ratio * zeta, de_scale = 100 ratio * zeta; beta_lo_ratio / beta_hi_ratio: the box)
tuner:
  scenario: paper_attitude_gust
  variants:
    - {label: 'tuned5 (rho 1, D measured)', controllers: [smc, eso_smc, feso_smc]}
    - {label: 'tuner e = y - x1_hat', controllers: [feso_smc], fuzzy: {error: negative_innovation}}
    - {label: 'tuner e = x_g - y (tracking)', controllers: [feso_smc], fuzzy: {error: tracking}}
    - {label: 'tuner step 5 %/step', controllers: [feso_smc], fuzzy: {delta_ratio: 0.05}}
    - {label: 'tuner step 5 %/step, box 0.7-3', controllers: [feso_smc],
       fuzzy: {delta_ratio: 0.05, beta_hi_ratio: 3.0}}
    - {label: 'tuner e_scale 0.2 zeta', controllers: [feso_smc], fuzzy: {e_scale_ratio: 0.2}}
    - {label: 'tuner e_scale 5 zeta', controllers: [feso_smc], fuzzy: {e_scale_ratio: 5.0}}
    - {label: 'observer rho 0.5', controllers: [eso_smc, feso_smc], params: {rho_obs: 0.5}}
    - {label: 'observer rho 1.5', controllers: [eso_smc, feso_smc], params: {rho_obs: 1.5}}
    - {label: 'SMC D x 0.25', controllers: [smc], params: {d_attitude: [8.75, 6.5, 7.5]}}
    - {label: 'SMC D x 0 (no bound term)', controllers: [smc], params: {d_attitude: [0.0, 0.0, 0.0]}}
    - {label: 'SMC D x 2', controllers: [smc], params: {d_attitude: [70.0, 52.0, 60.0]}}
# scripts/run_batch.sh's defaults: the paper's three tests, the three controllers of the paper
batch:
  scenarios: [paper_attitude_gust, paper_attitude_payload, paper_figure8]
  controllers: [smc, eso_smc, feso_smc]
