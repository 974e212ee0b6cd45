# Double-pinion planetary gear set (paper Section V). The paper gives n_p = 3 and
# no dimensions; reference/parameters.md §5 gives a consistent geometry with
# R_rg = R_sg + R_p1 + 2 R_p2 (outer pinion centre at R_sg + R_p1 + R_p2, as J_p* implies).
planetary:
  sun_radius: {value: 0.030, unit: m, source: "assumed (parameters.md §5)"}
  inner_pinion_radius: {value: 0.012, unit: m, source: "assumed (parameters.md §5)"}
  outer_pinion_radius: {value: 0.012, unit: m, source: "assumed (parameters.md §5)"}
  ring_radius: {value: 0.066, unit: m, source: "derived: R_sg + R_p1 + 2 R_p2 (parameters.md §5)"}
  pinions_per_level: {value: 3.0, unit: '-', source: "paper Section V: n_p = 3"}
  inner_pinion_mass: {value: 0.07, unit: kg, source: "assumed, steel pinion 24 mm x 20 mm (parameters.md §5)"}
  outer_pinion_mass: {value: 0.07, unit: kg, source: "assumed, steel pinion 24 mm x 20 mm (parameters.md §5)"}
  inner_pinion_inertia: {value: 5.0e-6, unit: kg m^2, source: "derived: m r^2 / 2 (parameters.md §5)"}
  outer_pinion_inertia: {value: 5.0e-6, unit: kg m^2, source: "derived: m r^2 / 2 (parameters.md §5)"}
  sun_inertia: {value: 2.0e-4, unit: kg m^2, source: "assumed (parameters.md §5)"}
  ring_inertia: {value: 5.0e-3, unit: kg m^2, source: "assumed, ring + forward clutch drum (parameters.md §5)"}
  carrier_inertia: {value: 1.5e-3, unit: kg m^2, source: "assumed (parameters.md §5)"}
