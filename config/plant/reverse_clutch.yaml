# Reverse clutch (holds the ring to the housing): friction eq. (3) with (20)-(21),
# piston eq. (4)-(6). No numbers in the paper. Sizing (D): holding the ring
# reacts R_rg/R_sg = 2.2 x the turbine torque (planetary.yaml radii): static
# capacity 794 N m, kinetic 624 N m at 0.5 MPa gauge (= 2.2 x 284 N m).
# R_e = 0.0768 m, A = 0.01634 m^2. The piston sits in the transmission case, so
# the aggregate should pass omega_housing = 0 (no centrifugal pressure); R_st is
# chosen anyway so that even at 6000 rpm P_cf = 18.3 kPa (299 N) < 600 N preload.
# Through one 2.5 mm^2 valve from 0.6 MPa: pack reached in 0.49 s, 90 % of the
# normal force at 0.66 s; drain through the same area releases the pack in 0.18 s.
reverse_clutch:
  friction_surfaces:
    value: 10
    unit: '-'
    source: "assumed (parameters.md 4.1 has 6; raised for the 2.2 torque factor)"
  outer_radius:
    value: 0.085
    unit: m
    source: "assumed (parameters.md 4.1 has 0.070; enlarged for capacity)"
  inner_radius:
    value: 0.068
    unit: m
    source: "assumed (parameters.md 4.1 has 0.055; enlarged with R_o)"
  bore_radius:
    value: 0.045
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
    source: "assumed (parameters.md 4.2); fill volume 24.5 cm^3"
  spring_preload:
    value: 600.0
    unit: N
    source: "assumed (parameters.md 4.2 has 400 N; raised for the larger piston)"
  spring_rate:
    value: 1.0e+5
    unit: N/m
    source: "assumed (parameters.md 4.2)"
  piston_damping:
    value: 1000.0
    unit: N s/m
    source: "assumed: oil squeeze/shear estimate; a few N at fill speed, damps the oil-column mode"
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
    value: 0.0672
    unit: m
    source: "chosen: 0.8 mm inside the piston face's rms radius 0.06801 m; only matters if the aggregate rotates this piston"
  pack_stiffness:
    value: 2.0e+7
    unit: N/m
    source: "assumed: as the forward clutch pack"
  pack_damping:
    value: 5.0
    unit: s/m
    source: "assumed: squeeze-film damping of the closed pack, Hunt-Crossley factor"
  stop_stiffness:
    value: 2.0e+7
    unit: N/m
    source: "assumed: soft housing stop; preload settles the piston 30 um into it"
  body_inertia:
    value: 2.0e-3
    unit: kg m^2
    source: "assumed J_rc (parameters.md 4.1)"
  torsional_stiffness:
    value: 1.0e+4
    unit: N m/rad
    source: "assumed k_rc, plate-carrier/case compliance (parameters.md 4.1)"
  torsional_damping:
    value: 5.0
    unit: N m s/rad
    source: "assumed B_rc (parameters.md 4.1); damping ratio 0.56 with J_rc"
