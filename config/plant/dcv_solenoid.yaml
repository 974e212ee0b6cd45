# The four proportional DCV solenoids (left = release, right = fill, on the
# primary and secondary DCV). ONE parameter set for all four (assumed).
# Coil: Vaughan & Gamble 1996 [26] structure, coefficients assumed
# (reference/parameters.md 9); 10 V ON / 0 V OFF (paper Section X).
dcv_solenoid:
  coil_resistance:
    value: 8.0
    unit: Ohm
    source: "Vaughan & Gamble 1996 structure, values assumed: reference/parameters.md 9 (1.25 A at 10 V)"
  flux_current_linear:
    value: 50.0
    unit: A/Wb
    source: "Vaughan & Gamble 1996 structure, values assumed: reference/parameters.md 9 (L_0 = 20 mH)"
  flux_current_cubic:
    value: 6.25e4
    unit: A/Wb^3
    source: "Vaughan & Gamble 1996 structure, values assumed: reference/parameters.md 9"
  force_coefficient_2:
    value: 1.25e5
    unit: N/Wb^2
    source: "Vaughan & Gamble 1996 structure, values assumed: reference/parameters.md 9 (~40 N at 1.25 A)"
  force_coefficient_4:
    value: 0.0
    unit: N/Wb^4
    source: "Vaughan & Gamble 1996 structure, values assumed: reference/parameters.md 9"
  force_coefficient_6:
    value: 0.0
    unit: N/Wb^6
    source: "Vaughan & Gamble 1996 structure, values assumed: reference/parameters.md 9"
