# Proportional solenoid voltages of the two 3-way 3-position directional control
# valves (DCV) of the CVT pulley cylinders (paper Section X: 10 V on, 0 V off),
# published by the CVT controller. The right solenoid pushes the spool towards
# fill, the left one towards release.

std_msgs/Header header
# Control tick this command is meant for.
uint64 tick
# Primary DCV left solenoid (release primary cylinder) [V], 0..12.
float64 primary_left_voltage_v
# Primary DCV right solenoid (fill primary cylinder) [V], 0..12.
float64 primary_right_voltage_v
# Secondary DCV left solenoid (release secondary cylinder) [V], 0..12.
float64 secondary_left_voltage_v
# Secondary DCV right solenoid (fill secondary cylinder) [V], 0..12.
float64 secondary_right_voltage_v
