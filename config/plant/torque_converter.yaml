# Hydrodynamic torque converter after Hrovat & Tobler [3] (and [17] for f_tc).
# Their numbers could not be retrieved; this set was derived in
# reference/parameters.md §3.2 by solving the steady state so that the unit looks
# like a compact-car converter (stall torque ratio ~2, coupling at SR ~0.85).
torque_converter:
  fluid_density: {value: 850.0, unit: kg/m^3, source: "ATF at ~80 C (parameters.md §7)"}
  impeller_radius: {value: 0.111, unit: m, source: "derived by steady-state tuning (parameters.md §3.2)"}
  turbine_radius: {value: 0.048, unit: m, source: "derived by steady-state tuning (parameters.md §3.2)"}
  stator_radius: {value: 0.058, unit: m, source: "derived by steady-state tuning (parameters.md §3.2)"}
  impeller_angle: {value: 0.0, unit: rad, source: "radial impeller blades (parameters.md §3.2)"}
  turbine_angle: {value: -0.92502450, unit: rad, source: "-53 deg, derived by tuning (parameters.md §3.2)"}
  stator_angle: {value: 1.02974426, unit: rad, source: "+59 deg, derived by tuning (parameters.md §3.2)"}
  flow_area: {value: 7.9e-3, unit: m^2, source: "derived by steady-state tuning (parameters.md §3.2)"}
  shock_loss: {value: 0.54, unit: '-', source: "derived by steady-state tuning (parameters.md §3.2)"}
  friction_loss: {value: 3.0, unit: '-', source: "derived by steady-state tuning (parameters.md §3.2)"}
  impeller_shape: {value: 3.6e-3, unit: m^2, source: "derived: mean r tan(a) x blade length (parameters.md §3.2)"}
  turbine_shape: {value: -2.3e-3, unit: m^2, source: "derived: mean r tan(a) x blade length (parameters.md §3.2)"}
  stator_shape: {value: 4.5e-4, unit: m^2, source: "derived: mean r tan(a) x blade length (parameters.md §3.2)"}
  fluid_inertia_length: {value: 0.36, unit: m, source: "assumed: mean torus path (parameters.md §3.2)"}
  impeller_inertia: {value: 0.06, unit: kg m^2, source: "assumed, impeller + cover (parameters.md §3.2)"}
  turbine_inertia: {value: 0.025, unit: kg m^2, source: "assumed, turbine + input shaft (parameters.md §3.2)"}
  stator_inertia: {value: 3.0e-3, unit: kg m^2, source: "assumed (parameters.md §3.2)"}
  loss_smoothing_velocity: {value: 0.01, unit: m/s, source: "assumed: losses oppose the through-flow, continuous at v = 0 (parameters.md §3.1)"}
