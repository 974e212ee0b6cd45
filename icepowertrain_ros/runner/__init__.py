# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""The offline closed loop (scenario -> controllers -> plant), without ROS.

* :mod:`.observation`: plant state -> controller observation and PlantState fields;
* :mod:`.record`: :class:`RunRecord` (a run as arrays) and switching :class:`Event`;
* :mod:`.offline`: :class:`ClosedLoop` (the tick logic, shared with the ROS
  lockstep graph) and :func:`run_offline`.

Imports are lazy so that ``from icepowertrain_ros.runner import run_offline``
does not load the model until it is used.
"""

__all__ = ['ClosedLoop', 'RunRecord', 'Event', 'TickRecord', 'run_offline']


def __getattr__(name):
    if name in ('ClosedLoop', 'TickRecord', 'run_offline'):
        from icepowertrain_ros.runner import offline
        return getattr(offline, name)
    if name in ('RunRecord', 'Event'):
        from icepowertrain_ros.runner import record
        return getattr(record, name)
    raise AttributeError(f'module {__name__!r} has no attribute {name!r}')
