# Effective gear mode and clutch sequencer phase of one 10 Hz control tick,
# published by the clutch sequencer together with its ClutchCommand. The TCC
# and CVT controllers act on the effective gear mode of the same tick (the
# sequencer runs first within a tick), so they wait for this message.

uint8 GEAR_NEUTRAL = 0
uint8 GEAR_DRIVE = 1
uint8 GEAR_REVERSE = 2

uint8 PHASE_NEUTRAL = 0
uint8 PHASE_APPLY_FORWARD = 1
uint8 PHASE_RELEASE_FORWARD = 2
uint8 PHASE_APPLY_REVERSE = 3
uint8 PHASE_RELEASE_REVERSE = 4

std_msgs/Header header
# Control tick this status is for (tick k covers [k*0.1 s, (k+1)*0.1 s)).
uint64 tick
# Effective gear mode of the transmission over the tick: one of GEAR_*.
uint8 effective_gear
# The driver's gear request the sequencer served this tick: one of GEAR_*.
uint8 gear_request
# Sequencer phase: one of PHASE_*.
uint8 phase
# The phase's name (NEUTRAL, APPLY_FORWARD, ...), for logs and plots.
string phase_name
