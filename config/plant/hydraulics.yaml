# Hydraulic supply: ATF, orifice law, pump, relief and reducing valves, lines.
# Paper Section VII (assumptions 1-5); values from reference/parameters.md section 7.
# All pressures absolute [Pa].
hydraulics:
  atf_density:
    value: 850.0
    unit: kg/m^3
    source: "assumed, ATF at ~80 C (830-860): reference/parameters.md 7"
  atf_viscosity:
    value: 0.009
    unit: Pa s
    source: "assumed, ATF at ~80 C (~10-12 cSt): reference/parameters.md 7"
  bulk_modulus:
    value: 1.0e9
    unit: Pa
    source: "assumed, effective value with entrained air and line compliance (pure oil 1.4-1.7 GPa): reference/parameters.md 7"
  discharge_coefficient:
    value: 0.61
    unit: '-'
    source: "sharp-edged orifice, literature value: reference/parameters.md 7 (paper assumption 4: constant)"
  tank_pressure:
    value: 1.0e5
    unit: Pa
    source: "paper assumption 1 (tank at atmosphere) and Table 3 (P_pump(0) = P_clutch(0) = 1e5 Pa)"
  orifice_transition_pressure:
    value: 1.0e4
    unit: Pa
    source: "assumed, because a fixed 0.1 bar laminar-turbulent transition limits the orifice law's zero-dP slope (stiffness) while staying within 3 % of the turbulent law above 30 kPa; the Re_cr = 12 form of reference/parameters.md 7.1 gives ~1 Pa for the DCV ports"
  pump_displacement:
    value: 1.91e-6
    unit: m^3/rad
    source: "assumed, 12 cm^3/rev (CVT pumps 10-20 cm^3/rev): reference/parameters.md 7.2"
  pump_slip_coefficient:
    value: 5.0e-8
    unit: '-'
    source: "Wilson-type model for ref. [24], derived for ~90 % volumetric efficiency at 2 MPa, 1000 rpm: reference/parameters.md 7.2"
  pump_viscous_coefficient:
    value: 4.0e4
    unit: '-'
    source: "Wilson-type model for ref. [24], derived for ~2-4 % torque loss: reference/parameters.md 7.2"
  pump_coulomb_coefficient:
    value: 0.03
    unit: '-'
    source: "assumed: reference/parameters.md 7.2"
  pump_drag_torque:
    value: 0.5
    unit: N m
    source: "assumed: reference/parameters.md 7.2"
  relief_crack_pressure:
    value: 5.5e6
    unit: Pa
    source: "assumed: the line pressure (crack + override) must stay below the controller's 6.5 MPa primary cylinder pressure bound (config/controllers.yaml), or every fill ends above it and the next interval releases; above the paper's 3.0 MPa initial cylinder pressure (Table 3); CVT line pressures 5-7 MPa: reference/parameters.md 7.3"
  relief_area_gain:
    value: 2.0e-11
    unit: m^2/Pa
    source: "assumed, fully open ~1e-5 m^2 at 0.5 MPa override: reference/parameters.md 7.3"
  reducer_set_pressure:
    value: 7.0e5
    unit: Pa
    source: "assumed, 0.6 MPa gauge (solenoid modulator pressures 0.4-0.8 MPa, reference/parameters.md 7.3) + 1e5 Pa tank"
  reducer_band:
    value: 5.0e4
    unit: Pa
    source: "assumed, because a 50 kPa closing band (parameters.md 7.3 suggests 20 kPa) lowers the quasi-static regulator's gain, hence its stiffness, while keeping the clutch supply within 0.05 MPa of the set point"
  reducer_max_area:
    value: 5.0e-6
    unit: m^2
    source: "assumed, because ~18 L/min at 4.3 MPa drop covers several clutch valves (2.5e-6 m^2 each) filling at once"
  pump_line_volume:
    value: 2.0e-4
    unit: m^3
    source: "assumed: reference/parameters.md 7.2"
  reduced_line_volume:
    value: 5.0e-5
    unit: m^3
    source: "assumed: reference/parameters.md 7.3"
  lube_bleed_conductance:
    value: 2.0e-11
    unit: m^3/(s Pa)
    source: "assumed, ~6 L/min lubrication/cooler flow at 5 MPa: reference/parameters.md 7.2"
  cavitation_pressure:
    value: 5.0e3
    unit: Pa
    source: "assumed: air release / vapour pressure of warm ATF (a few kPa absolute)"
  cavitation_band:
    value: 2.0e4
    unit: Pa
    source: "assumed: a falling chamber pressure comes to rest over 20 kPa above the cavitation pressure (keeps the rate continuous)"
