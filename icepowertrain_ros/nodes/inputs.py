# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""The plant's input vector from its command sources; clamping and the safe state. No ROS.

Five sources feed the 12 plant inputs (``layout.INPUTS`` order, which is also
the ``ActuatorVoltages.clamped_mask`` bit order):

============== ================= =================================== ====================
source         topic             fields -> inputs                    published by
============== ================= =================================== ====================
throttle       driver/throttle   voltage_v -> throttle_voltage_v     scenario_player
driver_input   driver/input      brake_force_n, (gear_request)       scenario_player
tcc            tcc/command       inflow/outflow_voltage_v            tcc_controller
clutch         clutch/command    forward/reverse in/outflow          clutch_sequencer
dcv            cvt/dcv_command   primary/secondary left/right        cvt_controller
============== ================= =================================== ====================

Invalid values are never integrated: a finite value outside its range is
clamped to the range, a NaN or infinite one is replaced by the safe-state
value of that input; either sets the input's bit in the mask.

The safe state (what the plant applies when a command source has been silent
too long in real-time mode): engine actuator at its idle voltage (2 V, paper
XI), every clutch (TCC, forward, reverse) and DCV solenoid off (0 V), the
brake pedal pressed with ``safe_brake_force_n``.
"""
import math

import numpy as np

from icepowertrain_ros.model import layout as L

__all__ = ['SOURCES', 'SOURCE_TOPICS', 'SOURCE_PUBLISHERS', 'SOURCE_FIELDS',
           'command_values', 'safe_inputs', 'clamp_inputs', 'mask_names', 'assemble']

SOURCES = ('throttle', 'driver_input', 'clutch', 'tcc', 'dcv')
SOURCE_TOPICS = {'throttle': 'driver/throttle', 'driver_input': 'driver/input',
                 'clutch': 'clutch/command', 'tcc': 'tcc/command', 'dcv': 'cvt/dcv_command'}
SOURCE_PUBLISHERS = {'throttle': 'scenario_player', 'driver_input': 'scenario_player',
                     'clutch': 'clutch_sequencer', 'tcc': 'tcc_controller',
                     'dcv': 'cvt_controller'}
SOURCE_FIELDS = {
    'throttle': (('voltage_v', L.U_THROTTLE),),
    'driver_input': (('brake_force_n', L.U_BRAKE),),
    'tcc': (('inflow_voltage_v', L.U_TCC_IN), ('outflow_voltage_v', L.U_TCC_OUT)),
    'clutch': (('forward_inflow_voltage_v', L.U_FC_IN),
               ('forward_outflow_voltage_v', L.U_FC_OUT),
               ('reverse_inflow_voltage_v', L.U_RC_IN),
               ('reverse_outflow_voltage_v', L.U_RC_OUT)),
    'dcv': (('primary_left_voltage_v', L.U_DCVP_L), ('primary_right_voltage_v', L.U_DCVP_R),
            ('secondary_left_voltage_v', L.U_DCVS_L),
            ('secondary_right_voltage_v', L.U_DCVS_R)),
}
"""``{source: ((message field, input index), ...)}``."""


def command_values(source, msg):
    """Return ``{input index: float}`` of one command message (any object with the fields)."""
    return {i: float(getattr(msg, field)) for field, i in SOURCE_FIELDS[source]}


def safe_inputs(idle_throttle_v=2.0, brake_force_n=250.0):
    """The safe-state input vector (module doc)."""
    u = np.zeros(L.N_INPUTS)
    u[L.U_THROTTLE] = idle_throttle_v
    u[L.U_BRAKE] = brake_force_n
    return u


def clamp_inputs(u, safe):
    """``(u_valid, mask)``: out-of-range values clamped, non-finite -> ``safe``; bit i: input i."""
    out = np.array(u, dtype=float)
    mask = 0
    for i, (_name, _unit, _desc, lo, hi) in enumerate(L.INPUTS):
        v = out[i]
        if not math.isfinite(v):
            out[i] = safe[i]
        elif v < lo:
            out[i] = lo
        elif v > hi:
            out[i] = hi
        else:
            continue
        mask |= 1 << i
    return out, mask


def mask_names(mask):
    """Input names of the set bits of a clamped mask."""
    return [name for i, name in enumerate(L.INPUT_NAMES) if mask & (1 << i)]


def assemble(values_by_source, fallback):
    """The raw 12-vector from ``{source: {index: value}}``; what is missing from ``fallback``."""
    u = np.array(fallback, dtype=float)
    for vals in values_by_source.values():
        for i, v in vals.items():
            u[i] = v
    return u
