# Equivalent longitudinal tyre of the quarter-car "average" model (paper IX-A):
# Magic Formula [6] with the load-normalised "simple, dry road" set (linear in
# F_z, so one tyre under M_v g = four identical tyres), rolling resistance
# (parameters.md 11.3). Implied (D), with F_z = 1200 kg x 9.81 = 11.77 kN:
# slip stiffness B C D F_z = 2.24e5 N per unit slip; peak 11.8 kN at kappa = 0.18;
# locked-wheel force 0.915 D F_z; below v_floor the tyre is a damper of
# 2.24e5 / 0.5 = 4.5e5 N s/m on the slip velocity.
tyre:
  mf_stiffness_factor:
    value: 10.0
    unit: '-'
    source: "parameters.md 11.2 'simple, dry road' (Simscape Magic Formula dry tarmac), slip as a fraction"
  mf_shape_factor:
    value: 1.9
    unit: '-'
    source: "parameters.md 11.2 'simple, dry road'"
  mf_peak_factor:
    value: 1.0
    unit: '-'
    source: "parameters.md 11.2 'simple, dry road' (mu_peak = 1.0)"
  mf_curvature_factor:
    value: 0.97
    unit: '-'
    source: "parameters.md 11.2 'simple, dry road'"
  rolling_coefficient:
    value: 0.012
    unit: '-'
    source: "assumed, passenger-car range 0.010-0.015 (parameters.md 11.3)"
  rolling_threshold_speed:
    value: 0.1
    unit: m/s
    source: "parameters.md 11.3 (Simscape Rolling Resistance tanh(4 v / v_th) smoothing)"
  slip_speed_floor:
    value: 0.5
    unit: m/s
    source: "chosen: keeps the creep-speed slip damping C_k/v_floor at 4.5e5 N s/m (wheel slip time constant ~0.1 ms with J_w = 3.6 kg m^2, not 0.02 ms as with 0.1 m/s); a 0.3 g launch then needs only 8 mm/s of slip velocity, physically invisible"
