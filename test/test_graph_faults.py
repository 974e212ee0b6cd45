# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Faults of the multi-process graph: a node killed and restarted rejoins; Ctrl-C stops it all.

(The single-process faults: silent controller, safe state, clamping, are in
test_nodes_faults.py.)
"""
import os
from pathlib import Path
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from _nodes_util import warm_model

from icepowertrain_ros.graph import Graph, GraphOptions


@pytest.fixture(scope='module', autouse=True)
def _warm():
    warm_model()


@pytest.mark.timeout(60)
def test_a_killed_node_restarted_rejoins_and_the_plant_goes_on(tmp_path):
    g = Graph(GraphOptions(scenario='stop_and_go', duration_s=30.0, record=False,
                           out_dir=str(tmp_path / 'run'), timeout_s=30.0, on_timeout='hold',
                           capture=True))
    seen = {}

    def progress(graph, monitor):
        if 'killed_at' not in seen and monitor.ticks >= 20:
            graph.signal_node('clutch_sequencer', signal.SIGKILL)
            graph.procs['clutch_sequencer'].wait(5)
            seen['killed_at'] = monitor.ticks
            seen['first_exit'] = graph.procs['clutch_sequencer'].returncode
            graph.start_node('clutch_sequencer')          # restarted (a fresh process)

    res = g.run(on_progress=progress)
    assert 'killed_at' in seen and seen['first_exit'] == -signal.SIGKILL
    assert seen['killed_at'] < 300                     # killed mid-run, not after it
    assert res.status == 'complete', res.message
    assert res.exit_codes['plant'] == 0 and res.exit_codes['clutch_sequencer'] == 0
    assert res.ticks == 300
    h = res.history
    assert list(h['u_tick']) == list(range(300))       # no tick lost or doubled
    assert np.isfinite(h['x']).all()
    assert res.diagnostics['time']['lockstep_timeouts'] == '0'
    assert int(res.diagnostics['time']['lockstep_resends']) > 0   # it waited, re-sending
    log = (tmp_path / 'run' / 'logs' / 'clutch_sequencer.log').read_text()
    assert log.count('clutch_sequencer ready') == 2, log      # the first and the restarted


def _children(pid):
    out = []
    for stat in Path('/proc').glob('[0-9]*/stat'):
        try:
            fields = stat.read_text().rsplit(')', 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(stat.parent.name))
    return out


def _alive(pid):
    try:
        fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    except OSError:
        return False
    return fields[0] != 'Z'


@pytest.mark.timeout(60)
def test_ctrl_c_stops_every_process_within_2_s(tmp_path):
    run = tmp_path / 'run'
    env = dict(os.environ, RCUTILS_COLORIZED_OUTPUT='0')
    proc = subprocess.Popen(
        [str(Path(sys.prefix) / 'bin' / 'icepowertrain'), 'graph', 'stop_and_go', '--mode',
         'realtime', '--no-record', '--out', str(run)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    try:
        end = time.monotonic() + 40
        plant_log = run / 'logs' / 'plant.log'
        while time.monotonic() < end:
            if plant_log.is_file() and 'plant ready' in plant_log.read_text():
                break
            time.sleep(0.1)
        time.sleep(2.0)                                 # running in real time now
        kids = _children(proc.pid)
        assert len(kids) == 5, kids
        assert proc.poll() is None
        t0 = time.monotonic()
        proc.send_signal(signal.SIGINT)                 # what a terminal's Ctrl-C does
        while any(_alive(k) for k in kids) and time.monotonic() - t0 < 10:
            time.sleep(0.01)
        stopped = time.monotonic() - t0
        out, err = proc.communicate(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert stopped < 2.0, f'nodes still running {stopped:.2f} s after SIGINT'
    assert proc.returncode == 130, out + err
    assert 'interrupted' in out
    # each node ended on SIGINT by itself (exit 0), none needed SIGTERM or SIGKILL
    for name in ('plant', 'clutch_sequencer', 'tcc_controller', 'cvt_controller',
                 'scenario_player'):
        assert f'{name} 0 (ok)' in out, out
