# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Two vehicles in one ROS domain, one namespace each, run at the same time: no cross-talk.

Each runs a different scenario through its own graph (``--namespace``,
``--private-clock``); each one's whole state history must equal its own
offline run, which it would not if a node of one heard the other's topics.
"""
import os
from pathlib import Path
import subprocess
import sys

import numpy as np
import pytest

from _nodes_util import assert_equals_offline, warm_model

VEHICLES = {'/vehicle_1': ('stop_and_go', 5.0), '/vehicle_2': ('traffic', 5.0)}


@pytest.mark.timeout(60)
def test_two_namespaced_graphs_in_one_domain_do_not_cross_talk(tmp_path):
    warm_model()
    env = dict(os.environ, RCUTILS_COLORIZED_OUTPUT='0')
    procs = {}
    for ns, (scenario, duration) in VEHICLES.items():
        name = ns.strip('/')
        procs[ns] = subprocess.Popen(
            [str(Path(sys.prefix) / 'bin' / 'icepowertrain'), 'graph', scenario, '--duration',
             str(duration), '--namespace', ns, '--private-clock', '--no-record',
             '--out', str(tmp_path / name), '--save-history', str(tmp_path / f'{name}.npz')],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    outs = {ns: p.communicate(timeout=55) for ns, p in procs.items()}
    for ns, p in procs.items():
        assert p.returncode == 0, outs[ns]
    for ns, (scenario, duration) in VEHICLES.items():
        name = ns.strip('/')
        h = np.load(tmp_path / f'{name}.npz', allow_pickle=True)
        assert_equals_offline({k: h[k] for k in h.files}, scenario, duration)
        log = (tmp_path / name / 'logs' / 'plant.log').read_text()
        assert f'[{name}.plant]' in log           # the node ran in its namespace
