# Torque converter clutch (lock-up clutch): friction eq. (3), piston eq. (4)-(6),
# damper of eq. (1b)/(1d). The paper gives no numbers (Section XI: converter data
# from [3], which has no lock-up clutch); values from reference/parameters.md
# sections 3 and 4 unless stated. Implied (D): R_e = 0.1080 m, A = 0.04139 m^2,
# static capacity 598 N m at 0.5 MPa gauge (4.3 x the 140 N m engine maximum;
# 140 N m needs 134 kPa gauge), centrifugal P_cf = 8.5 kPa (353 N on the piston)
# at 6000 rpm and 2.1 kPa (88 N) at 3000 rpm, below the 800 N spring preload.
# Through one 2.5 mm^2 valve from 0.6 MPa: pack reached in 0.8 s, 90 % of the
# normal force at 1.0 s; drain through the same area releases the pack in 0.27 s.
tcc:
  friction_surfaces:
    value: 2
    unit: '-'
    source: "assumed: single lock-up plate, two faces (parameters.md 4.1)"
  outer_radius:
    value: 0.120
    unit: m
    source: "assumed (parameters.md 4.1)"
  inner_radius:
    value: 0.095
    unit: m
    source: "assumed (parameters.md 4.1)"
  bore_radius:
    value: 0.035
    unit: m
    source: "assumed (parameters.md 4.1)"
  coulomb_friction:
    value: 0.11
    unit: '-'
    source: "assumed, paper-based wet friction 0.10-0.13 (parameters.md 4.1)"
  static_friction:
    value: 0.14
    unit: '-'
    source: "assumed (parameters.md 4.1)"
  stribeck_speed:
    value: 1.0
    unit: rad/s
    source: "assumed, range 0.5-5 (parameters.md 4.1)"
  stribeck_exponent:
    value: 1.0
    unit: '-'
    source: "assumed, range 1-2 (parameters.md 4.1)"
  viscous_friction:
    value: 2.0e-4
    unit: s/rad
    source: "assumed; keeps dmu/dw >= 0 at high slip, anti-shudder (parameters.md 4.1)"
  piston_mass:
    value: 1.0
    unit: kg
    source: "assumed (parameters.md 4.2)"
  dead_volume:
    value: 5.0e-5
    unit: m^3
    source: "assumed (parameters.md 4.2)"
  clearance_stroke:
    value: 1.0e-3
    unit: m
    source: "assumed: 1.0 mm instead of parameters.md's 1.5 mm, so the large piston fills (41 cm^3) in ~0.8 s through one 2.5 mm^2 solenoid valve at 0.5 MPa"
  spring_preload:
    value: 800.0
    unit: N
    source: "assumed, raised from parameters.md's 100 N: holds the centrifugal residual (353 N at 6000 rpm) and gives ~20 kPa of drain pressure so the large piston releases within ~0.3 s"
  spring_rate:
    value: 1.0e+5
    unit: N/m
    source: "assumed (parameters.md 4.2 has 5e4 N/m for the TCC, 1e5 N/m for FC/RC)"
  piston_damping:
    value: 2000.0
    unit: N s/m
    source: "assumed: oil squeeze/shear on a 0.041 m^2 face (order estimate mu L b^3/h^3 ~ 1e3-1e4); 2 N at the ~1 mm/s fill speed, damps the oil-column mode"
  seal_pressure_friction:
    value: 1.5e-5
    unit: N/Pa
    source: "assumed (parameters.md 4.2)"
  seal_base_friction:
    value: 10.0
    unit: N
    source: "assumed (parameters.md 4.2)"
  seal_velocity_scale:
    value: 1.0e-3
    unit: m/s
    source: "assumed (parameters.md 4.2)"
  oil_surface_radius:
    value: 0.0881
    unit: m
    source: "chosen: 0.29 mm inside the piston face's rms radius 0.08839 m, i.e. a nearly balanced piston (a lock-up piston has converter oil on both faces); residual P_cf = 8.5 kPa (353 N) at 6000 rpm. Sensitive: +-0.05 mm moves the 6000 rpm residual force by -+61 N"
  pack_stiffness:
    value: 1.0e+8
    unit: N/m
    source: "assumed: one plate without cushion springs (facing compression + cover deflection), stiffer than the FC/RC packs; 0.05 mm of extra stroke at the 140 N m holding force (4.6 kN), so releasing a 0.5 MPa apply only has to drain 5.7 cm^3"
  pack_damping:
    value: 5.0
    unit: s/m
    source: "assumed: squeeze-film damping of the closed pack, Hunt-Crossley factor; c = alpha F_n (e.g. 2.3e4 N s/m at 4.6 kN)"
  stop_stiffness:
    value: 2.0e+7
    unit: N/m
    source: "assumed: soft housing stop; preload settles the piston 40 um into it"
  body_inertia:
    value: 8.0e-3
    unit: kg m^2
    source: "assumed J_tcc, lock-up piston/plate (parameters.md 3.2)"
  torsional_stiffness:
    value: 1000.0
    unit: N m/rad
    source: "assumed k_tc, TCC damper springs ~17 N m/deg (parameters.md 3.2)"
  torsional_damping:
    value: 1.0
    unit: N m s/rad
    source: "assumed B_tc (parameters.md 3.2); damping ratio 0.18 with J_tcc"
