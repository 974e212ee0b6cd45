# 3-way 3-position proportional DCV (paper Section VII-A, Table 2, eqs. 30-34).
# ONE geometry for the primary and the secondary DCV (assumed). Geometry from
# reference/parameters.md 8.1, derived so that all nine modes exist, every alpha
# of eq. (31) lies in [0, 1] and all areas are continuous; L_flow = L_land and
# L_valve = 2 (L_spr + L_flow) are implied (see icepowertrain_ros/model/dcv.py).
dcv:
  port_width:
    value: 1.0e-3
    unit: m
    source: "assumed: reference/parameters.md 8.1"
  land_length:
    value: 4.0e-3
    unit: m
    source: "derived, L_land = L_flow so alpha4, alpha5 span [0, 1]: reference/parameters.md 8.1 rule 2"
  rod_length:
    value: 6.0e-3
    unit: m
    source: "derived, L_flow + w (5 mm) < L_rod < 2 L_flow - w (7 mm): reference/parameters.md 8.1 rule 1"
  spring_chamber_length:
    value: 26.5e-3
    unit: m
    source: "derived, hold centre L_spr - L_rod/2 = 23.5 mm = paper Table 3 initial spool position: reference/parameters.md 8.1"
  spool_diameter:
    value: 8.0e-3
    unit: m
    source: "assumed: reference/parameters.md 8.1"
  radial_clearance:
    value: 5.0e-6
    unit: m
    source: "assumed: reference/parameters.md 8.1"
  rod_diameter:
    value: 4.0e-3
    unit: m
    source: "assumed: reference/parameters.md 8.1"
  solenoid_rod_diameter:
    value: 3.0e-3
    unit: m
    source: "assumed: reference/parameters.md 8.1"
  port_diameter:
    value: 12.0e-3
    unit: m
    source: "assumed: reference/parameters.md 8.1"
  spool_mass:
    value: 0.03
    unit: kg
    source: "assumed, spool + armatures: reference/parameters.md 8.1"
  centring_stiffness:
    value: 6.0e3
    unit: N/m
    source: "assumed, two 3e3 N/m centring springs acting together (reference/parameters.md 8.1), preloaded against each other"
  spool_damping:
    value: 25.0
    unit: N s/m
    source: "assumed, because zeta = 0.93 keeps the return from either end stop inside H0 with >= 0.2 mm margin even with the flow forces (checked at 5.2 MPa supply, 1-5 MPa cylinder); reference/parameters.md 8.1's 10 N s/m (zeta = 0.37) overshoots into R1/F1 and briefly opens the tank or pump port"
  half_stroke:
    value: 2.25e-3
    unit: m
    source: "assumed, because end stops at 23.5 -/+ 2.25 mm lie inside R0 and F0 (full flow, no secondary flow); at the +/-3.5 mm extremes of reference/parameters.md 8.1 the cylinder port of eq. (31a) is shut"
  end_stop_stiffness:
    value: 1.0e6
    unit: N/m
    source: "assumed, because ~30 um penetration under the ~30 N net solenoid force keeps the spool inside F0/R0"
  end_stop_damping:
    value: 250.0
    unit: N s/m
    source: "assumed, because zeta ~ 0.7 of the spool on the stop spring avoids a lightly damped stiff mode"
  flow_force_factor:
    value: 0.70
    unit: '-'
    source: "steady flow force 2 C_d C_v A dP cos(69 deg), C_v = 0.98: reference/parameters.md 8.2 (paper assumption 7: no flow-force compensation)"
  closed_port_leakage_area:
    value: 1.0e-12
    unit: m^2
    source: "assumed, closed-orifice leakage area (Simscape default 1e-12 m^2): reference/parameters.md 7.1"
  cylinder_line_area:
    value: 3.0e-7
    unit: m^2
    source: "assumed, because the paper drives the DCVs with 10 V / 0 V only, at 10 Hz: the line restrictor (0.6 mm diameter) limits a fully open DCV to ~1-2 L/min at 1-5 MPa, so that one 0.1 s interval moves the ratio by ~0.01 (less than the controller's 1 % arrival band, eq. 38-42); the port itself (eq. 32, 25 mm^2) would pass ~100 L/min and move the ratio by ~0.1 per interval, which the rule-based controller cannot land"
  quasi_static_valve_chamber:
    value: 1.0
    unit: '-'
    source: "assumed, because the valve chamber's time constant is ~0.1 us (B/V over ~0.3 cm^3, open through up to 25 mm^2), far below anything the controllers or the cylinders see: 1 takes (34b) at its quasi-static limit (zero net inflow, icepowertrain_ros/model/dcv.py), 0 keeps its pressure state. Measured on the traffic case: 1 needs 0.70M derivative evaluations and 9.5k Jacobians for 150 s against 1.06M and 20.9k, because with the state the integrator followed a 3.7 MPa collapse within ~20 us every time a spool opened a port"
