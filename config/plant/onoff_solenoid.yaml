# The six clutch on/off solenoid valves (TCC, forward, reverse clutch; inflow and
# outflow each). ONE parameter set for all six (assumed: the paper gives none).
# Coil: Vaughan & Gamble 1996 [26] structure, coefficients assumed
# (reference/parameters.md 9); 5 V ON / 0 V OFF (paper Section XI).
onoff_solenoid:
  coil_resistance:
    value: 5.0
    unit: Ohm
    source: "Vaughan & Gamble 1996 structure, values assumed: reference/parameters.md 9 (1 A at 5 V)"
  flux_current_linear:
    value: 50.0
    unit: A/Wb
    source: "Vaughan & Gamble 1996 structure, values assumed: reference/parameters.md 9 (1/a1 = L_0 = 20 mH, L/R = 4 ms)"
  flux_current_cubic:
    value: 6.25e4
    unit: A/Wb^3
    source: "Vaughan & Gamble 1996 structure, values assumed: reference/parameters.md 9"
  force_coefficient_2:
    value: 1.25e5
    unit: N/Wb^2
    source: "Vaughan & Gamble 1996 structure, values assumed: reference/parameters.md 9 (~30 N at 1 A)"
  force_coefficient_4:
    value: 0.0
    unit: N/Wb^4
    source: "Vaughan & Gamble 1996 structure, values assumed: reference/parameters.md 9"
  force_coefficient_6:
    value: 0.0
    unit: N/Wb^6
    source: "Vaughan & Gamble 1996 structure, values assumed: reference/parameters.md 9"
  stroke:
    value: 1.0e-3
    unit: m
    source: "assumed: reference/parameters.md 9"
  return_spring_rate:
    value: 1.0e4
    unit: N/m
    source: "assumed: reference/parameters.md 9"
  return_spring_preload:
    value: 5.0
    unit: N
    source: "assumed, because a preload keeps the valve seated at 0 V and lets it start opening only above ~0.33 A"
  armature_damping:
    value: 100.0
    unit: N s/m
    source: "assumed, because with (30 N - 15 N) net force it gives a ~10 ms stroke (open well within 50 ms) and an overdamped armature (critical damping with m = 0.02 kg is 28 N s/m)"
  end_stop_stiffness:
    value: 1.0e6
    unit: N/m
    source: "assumed, because it limits end-stop penetration to ~15 um (1.5 % of stroke) with a 0.1 ms time constant"
  open_area:
    value: 2.5e-6
    unit: m^2
    source: "assumed, 1.8 mm orifice, ~3.5 L/min at 0.6 MPa: reference/parameters.md 9"
  leakage_area:
    value: 1.0e-12
    unit: m^2
    source: "assumed, closed-orifice leakage area (Simscape default 1e-12 m^2): reference/parameters.md 7.1"
