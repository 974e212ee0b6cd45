# Quarter-car "average" longitudinal model (paper Section IX): the whole mass in
# (35), all four wheels lumped into one equivalent wheel (36) whose tyre carries
# F_z = M_v g. Compact CVT car, reference/parameters.md 12.
vehicle:
  mass:
    value: 1200.0
    unit: kg
    source: "assumed, compact CVT car with driver 1100-1300 kg (parameters.md 12)"
  gravity:
    value: 9.81
    unit: m/s^2
    source: "standard gravity"
  frontal_area:
    value: 2.2
    unit: m^2
    source: "assumed (parameters.md 12)"
  drag_coefficient:
    value: 0.32
    unit: '-'
    source: "assumed (parameters.md 12)"
  air_density:
    value: 1.225
    unit: kg/m^3
    source: "ISA sea level (parameters.md 12)"
  road_slope:
    value: 0.0
    unit: rad
    source: "paper case studies: level road (no slope mentioned)"
  wheel_radius:
    value: 0.29
    unit: m
    source: "assumed, 185/60R15 effective rolling radius (parameters.md 12)"
  wheel_inertia:
    value: 3.6
    unit: kg m^2
    source: "derived: four wheels x 0.9 kg m^2 (wheel + tyre + disc + hub, parameters.md 12), lumped as the quarter-car's equivalent wheel"
  final_drive_ratio:
    value: 0.2222222222
    unit: '-'
    source: "chosen: final drive 4.5 (r_d = 1/4.5, paper convention w_w = r_d w_scvt); with the paper's shift schedule (39) the upshifts at 25/65/135 km/h fall at ~2400/4000/4600 rpm, and LOW (10.3 overall) still gives ~0.8 g at converter stall (parameters.md 12 argues 4.0-4.5)"
  differential_efficiency:
    value: 0.96
    unit: '-'
    source: "assumed (parameters.md 12)"
  differential_loss_speed:
    value: 0.5
    unit: rad/s
    source: "chosen: the loss fades in below ~0.15 m/s of wheel speed (numerical smoothing of sgn(w_w); a stationary differential dissipates nothing)"
