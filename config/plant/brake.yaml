# Vacuum-booster hydraulic brake after Gerdes & Hedrick [29], reduced to pedal,
# booster apply chamber (state), quasi-static master cylinder, lumped wheel
# cylinders (state). No numbers in the paper; reference/parameters.md 10.
# Calibration (D): 300 N pedal -> booster assist (R_s - 1) G F - F_vb = 2050 N
# (dP_a = 41 kPa, needs P_m < 59 kPa, i.e. an idling engine), F_mc = 2950 N,
# P_mc = 7.62 MPa gauge, T_b = 2390 N m = 0.70 g for 1200 kg on R_w = 0.29 m.
# Brake fluid consumed at 7.62 MPa: 7.6 cm^3 (20 mm master-cylinder stroke).
# No pressure below 19 N pedal force (return spring + valve bias).
# Lag (D, at P_m = 35 kPa): 300 N step -> 63 % of torque in 0.10 s, 90 % in 0.15 s;
# release -> 10 % in 0.19 s.
brake:
  pedal_ratio:
    value: 3.5
    unit: '-'
    source: "assumed (parameters.md 10)"
  servo_ratio:
    value: 3.0
    unit: '-'
    source: "calibrated: 300 N pedal gives 0.70 g with the torque gain below (boosters 2-7)"
  diaphragm_area:
    value: 0.05
    unit: m^2
    source: "assumed, ~10 in booster (parameters.md 10)"
  apply_volume:
    value: 1.0e-3
    unit: m^3
    source: "assumed (parameters.md 10)"
  air_valve_area:
    value: 2.5e-5
    unit: m^2
    source: "calibrated: half of parameters.md 10's 5e-5 m^2, so the apply chamber reaches 63 % of its step in ~0.08 s (choked inflow ~4 g/s)"
  air_valve_discharge:
    value: 0.7
    unit: '-'
    source: "assumed, short poppet orifice"
  valve_full_open_force:
    value: 200.0
    unit: N
    source: "assumed: port fully open at 10 % of the 300 N-pedal assist force; regulation time constant near lap ~14 ms"
  valve_bias_force:
    value: 50.0
    unit: N
    source: "assumed: air-valve spring bias; vacuum port a quarter open at rest, no assist below 7 N pedal (jump-in), 1 kPa less apply pressure when regulating"
  air_temperature:
    value: 293.0
    unit: K
    source: "assumed, ambient"
  air_transition_pressure:
    value: 500.0
    unit: Pa
    source: "chosen: linearises the nozzle law below 0.5 kPa drop (finite Jacobian); error < 1 % of the 42 kPa assist"
  atmospheric_pressure:
    value: 1.0e+5
    unit: Pa
    source: "paper assumption 1 and Table 3: P_tank = atmosphere = 1e5 Pa"
  return_spring_force:
    value: 150.0
    unit: N
    source: "assumed (parameters.md 10): no pressure below ~14 N pedal force"
  master_cylinder_area:
    value: 3.87e-4
    unit: m^2
    source: "assumed, 22.2 mm bore (parameters.md 10)"
  fluid_density:
    value: 1050.0
    unit: kg/m^3
    source: "assumed, DOT 4 (parameters.md 10)"
  line_area:
    value: 1.2e-6
    unit: m^2
    source: "calibrated: 1.24 mm equivalent orifice (parameters.md 10 has 1.5 mm), so a 300 N step reaches 63 % of its torque in 0.10 s and 90 % in 0.15 s, release to 10 % in 0.19 s"
  line_discharge:
    value: 0.7
    unit: '-'
    source: "assumed"
  line_transition_pressure:
    value: 1.0e+4
    unit: Pa
    source: "chosen: laminar below 10 kPa drop; wheel-pressure time constant near equilibrium ~3 ms"
  wheel_compliance:
    value: 1.0e-12
    unit: m^3/Pa
    source: "assumed: ~2 cm^3 per wheel circuit at 7.75 MPa incl. hoses (parameters.md 10's 2e-11 would need 155 cm^3, more than a master cylinder displaces)"
  torque_gain:
    value: 3.135e-4
    unit: N m/Pa
    source: "calibrated: 300 N pedal -> 0.70 g; = 4 wheels x 2 mu_pad A_cal r_eff with mu_pad 0.35, A_cal 1.02e-3 m^2, r_eff 0.11 m (parameters.md 10 structure)"
