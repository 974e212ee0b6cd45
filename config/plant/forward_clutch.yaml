# Forward clutch (locks the sun to the ring): friction eq. (3) with (20)-(21),
# piston eq. (4)-(6) ("the clutch actuation dynamics follows the same dynamics
# as depicted in (4), (5) and (6)", Section V-C). No numbers in the paper.
# Sizing (D): in this double-pinion set with the carrier as output, locking sun
# and ring puts R_rg/(R_rg - R_sg) = 1.83 x the turbine torque through this clutch
# (planetary.yaml radii), so it is sized above the brief's >= 280 N m: static
# capacity 668 N m, kinetic 525 N m at 0.5 MPa gauge (the 0.6 MPa absolute reduced
# supply), = 1.83 x 286 N m. R_e = 0.0723 m, A = 0.01456 m^2. Centrifugal
# P_cf = 16.8 kPa (245 N) at 6000 rpm, 4.2 kPa (61 N) at 3000 rpm, below the
# 500 N preload.
# Through one 2.5 mm^2 valve from 0.6 MPa: pack reached in 0.44 s, 90 % of the
# normal force at 0.57 s; drain through the same area releases the pack in 0.15 s.
forward_clutch:
  friction_surfaces:
    value: 10
    unit: '-'
    source: "assumed: 5 friction plates (parameters.md 4.1 has 8; raised for the 1.83 torque factor)"
  outer_radius:
    value: 0.080
    unit: m
    source: "assumed (parameters.md 4.1 has 0.070; enlarged for capacity)"
  inner_radius:
    value: 0.064
    unit: m
    source: "assumed (parameters.md 4.1 has 0.055; enlarged with R_o)"
  bore_radius:
    value: 0.042
    unit: m
    source: "assumed (parameters.md 4.1 has 0.040)"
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
    source: "assumed (parameters.md 4.1)"
  piston_mass:
    value: 0.3
    unit: kg
    source: "assumed (parameters.md 4.2)"
  dead_volume:
    value: 2.0e-5
    unit: m^3
    source: "assumed (parameters.md 4.2)"
  clearance_stroke:
    value: 1.5e-3
    unit: m
    source: "assumed (parameters.md 4.2); fill volume 21.8 cm^3"
  spring_preload:
    value: 500.0
    unit: N
    source: "assumed (parameters.md 4.2 has 400 N; raised for the larger piston and the centrifugal residual)"
  spring_rate:
    value: 1.0e+5
    unit: N/m
    source: "assumed (parameters.md 4.2)"
  piston_damping:
    value: 1000.0
    unit: N s/m
    source: "assumed: oil squeeze/shear estimate; 4 N at the ~4 mm/s fill speed, damps the oil-column mode"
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
    value: 0.0631
    unit: m
    source: "chosen: 0.8 mm inside the piston face's rms radius 0.06389 m (balance chamber modelled by R_st); residual P_cf = 16.8 kPa at 6000 rpm"
  pack_stiffness:
    value: 2.0e+7
    unit: N/m
    source: "assumed: 10 paper facings (E ~ 25 MPa, 0.4 mm) in series with separator cushion; 0.33 mm extra stroke at 6.6 kN"
  pack_damping:
    value: 5.0
    unit: s/m
    source: "assumed: squeeze-film damping of the closed pack, Hunt-Crossley factor"
  stop_stiffness:
    value: 2.0e+7
    unit: N/m
    source: "assumed: soft housing stop; preload settles the piston 25 um into it"
  body_inertia:
    value: 2.0e-3
    unit: kg m^2
    source: "assumed J_fc (parameters.md 4.1)"
  torsional_stiffness:
    value: 1.0e+4
    unit: N m/rad
    source: "assumed k_fc, hub/shaft compliance (parameters.md 4.1)"
  torsional_damping:
    value: 5.0
    unit: N m s/rad
    source: "assumed B_fc (parameters.md 4.1); damping ratio 0.56 with J_fc"
