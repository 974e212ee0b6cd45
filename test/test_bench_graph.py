# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""`icepowertrain bench graph`: offline and graph figures of one case, per node executor."""
import re

import pytest

from _nodes_util import warm_model

from icepowertrain_ros import cli


@pytest.mark.timeout(120)
def test_both_executors_are_run_and_reported(capsys):
    warm_model()
    cli.main(['bench', 'graph', 'stop_and_go:1', '--repeat', '1', '--executor', 'both'])
    out = capsys.readouterr().out
    assert 'stop_and_go, 1 s simulated' in out
    assert re.search(r'offline runner: [0-9.]+x real time', out)
    for ex in ('events', 'single'):
        m = re.search(rf'lockstep graph \({ex} executor\): ([0-9.]+)x real time .*; 10 ticks; '
                      r'complete', out)
        assert m and float(m.group(1)) > 0.0, out
    # the plant's own split of its wall time, once per executor
    assert len(re.findall(r'waiting for commands [0-9.]+ s, integrating', out)) == 2
