# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""`icepowertrain bench loop`: the closed loop's cost window by window adds up to the run."""
import numpy as np

from icepowertrain_ros import cli
from icepowertrain_ros.bench import closed_loop


def test_the_windows_cover_every_tick_and_count_the_dcv_toggles():
    record, rows = closed_loop.run('traffic', duration_s=16.0, window_s=4.0, sample_dt=None)
    assert record.status == 'complete' and [r[0] for r in rows] == [0.0, 4.0, 8.0, 12.0]
    # the DCV toggles per window, counted from the applied inputs independently
    dcv = [i for i, n in enumerate(closed_loop.L.INPUT_NAMES)
           if n.startswith(('primary_', 'secondary_'))]
    on = record.u[:, dcv] > 5.0
    for t0, *_rest, toggles in rows:
        sel = (record.tick_t >= t0 - 1e-9) & (record.tick_t < t0 + 4.0 - 1e-9)
        w = on[sel]
        assert toggles == int(np.sum(w[1:] != w[:-1]))   # each solenoid's switchings
    # the CVT controller is idle until its start gap after the forward clutch locks
    # (~5.5 s + 2.5 s), then shifts: toggles only from the 8 s window on
    assert rows[0][6] == 0 and rows[1][6] == 0 and sum(r[6] for r in rows[2:]) > 0
    assert all(r[2] > 0 and r[4] > 0 for r in rows)   # evaluations, steps in every window
    assert sum(r[5] for r in rows) == len(record.events)


def test_the_command_prints_the_table(capsys):
    assert cli.main(['bench', 'loop', 'stop_and_go', '--duration', '2', '--window', '1']) == 0
    out = capsys.readouterr().out
    assert 'stop_and_go, closed loop offline: 2.0 s simulated' in out
    assert len([ln for ln in out.splitlines() if ln.strip()[:1].isdigit()]) == 2
    assert cli.main(['bench', 'loop', 'stop_and_go', '--window', '0']) == 2
