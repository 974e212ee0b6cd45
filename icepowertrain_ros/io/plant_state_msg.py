# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Render ``msg_defs/msg/PlantState.msg`` from the model's state layout.

The plant's state vector (model/layout.py) is the single source of the
message's fields, so the two cannot drift apart (test_io_plant_state_msg
checks the committed file against this rendering). Regenerate with::

    python -m icepowertrain_ros.io.plant_state_msg > msg_defs/msg/PlantState.msg
"""
from icepowertrain_ros.model import layout as L

_HEADER = """\
# Full state of the powertrain + vehicle plant at one instant, every state by
# name, followed by the discrete modes and the derived quantities people plot.
# Generated from icepowertrain_ros/model/layout.py by
#   python -m icepowertrain_ros.io.plant_state_msg > msg_defs/msg/PlantState.msg
# Do not edit by hand. Units are SI, stated per field.

uint8 CLUTCH_OPEN = 0
uint8 CLUTCH_SLIPPING = 1
uint8 CLUTCH_LOCKED = 2

std_msgs/Header header
# Control tick whose end this state is (state after integrating tick - 1).
uint64 tick
# Simulated time [s].
float64 sim_time_s
"""


def render():
    """Return the text of PlantState.msg."""
    lines = [_HEADER, '# --- continuous states ---']
    for name, unit, desc in L.STATES:
        lines.append(f'# {desc} [{unit}]')
        lines.append(f'float64 {name}')
    lines.append('')
    lines.append('# --- discrete modes (0/1) ---')
    for name, desc in L.MODES:
        lines.append(f'# {desc}')
        lines.append(f'bool {name}')
    lines.append('# Clutch states for controllers: CLUTCH_OPEN (no normal force), '
                 'CLUTCH_SLIPPING, CLUTCH_LOCKED.')
    for name in ('tcc_state', 'forward_clutch_state', 'reverse_clutch_state'):
        lines.append(f'uint8 {name}')
    lines.append('')
    lines.append('# --- derived quantities ---')
    for name, unit, desc in L.OUTPUTS:
        lines.append(f'# {desc} [{unit}]')
        lines.append(f'float64 {name}')
    return '\n'.join(lines) + '\n'


if __name__ == '__main__':  # pragma: no cover - a command
    print(render(), end='')
