# Driver inputs of one 10 Hz control tick (published by the scenario player or
# by a user's longitudinal controller). The engine actuator voltage is a
# separate command (ThrottleCommand); this message carries what a driver does
# with the brake pedal and the gear lever.

uint8 GEAR_NEUTRAL = 0
uint8 GEAR_DRIVE = 1
uint8 GEAR_REVERSE = 2

std_msgs/Header header
# Control tick this input is meant for (tick k covers [k*0.1 s, (k+1)*0.1 s)).
uint64 tick
# Force on the brake pedal [N], >= 0 (input of the vacuum-booster brake model).
float64 brake_force_n
# Requested gear mode: one of GEAR_NEUTRAL, GEAR_DRIVE, GEAR_REVERSE.
uint8 gear_request
