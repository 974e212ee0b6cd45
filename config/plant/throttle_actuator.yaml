# Throttle linear actuator: DC motor + ball screw + throttle return spring.
# Reference [28] of the paper is a ball-screw actuator; no numbers are given, so
# the set below is assumed and calibrated (reference/parameters.md §2).
throttle_actuator:
  armature_resistance: {value: 2.0, unit: ohm, source: "assumed, small 12 V DC motor (parameters.md §2)"}
  armature_inductance: {value: 1.0e-3, unit: H, source: "assumed, small 12 V DC motor (parameters.md §2)"}
  motor_constant: {value: 0.01, unit: N m/A, source: "assumed (parameters.md §2)"}
  rotor_inertia: {value: 2.0e-6, unit: kg m^2, source: "assumed, rotor + screw (parameters.md §2)"}
  viscous_friction: {value: 5.0e-5, unit: N m s/rad, source: "assumed (parameters.md §2)"}
  screw_lead: {value: 2.0e-3, unit: m, source: "assumed, 2 mm lead ball screw (parameters.md §2)"}
  lever_arm: {value: 0.02, unit: m, source: "assumed (parameters.md §2)"}
  spring_rate: {value: 2.2785, unit: N m/rad, source: "derived: 12 V gives the 90 deg wide-open angle (Section XI range 0-12 V)"}
  spring_preload: {value: 0.1909, unit: N m, source: "derived: 2 V (Section XI idle input) gives 11 deg, the opening at which the engine idles at ~800 rpm"}
  angle_max: {value: 1.5707963, unit: rad, source: "assumed: throttle plate wide open at 90 deg"}
  stop_stiffness: {value: 200.0, unit: N m/rad, source: "assumed, stiff compared with the return spring (100x)"}
  stop_damping: {value: 0.5, unit: N m s/rad, source: "assumed, keeps the stop contact well damped"}
