# Forward and reverse clutch on/off solenoid valve voltages of the double-pinion
# planetary Drive/Neutral/Reverse set (5 V on, 0 V off), published by the
# clutch sequencer.

std_msgs/Header header
# Control tick this command is meant for.
uint64 tick
# Forward clutch inflow solenoid [V], 0..12.
float64 forward_inflow_voltage_v
# Forward clutch outflow solenoid [V], 0..12.
float64 forward_outflow_voltage_v
# Reverse clutch inflow solenoid [V], 0..12.
float64 reverse_inflow_voltage_v
# Reverse clutch outflow solenoid [V], 0..12.
float64 reverse_outflow_voltage_v
