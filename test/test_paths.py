# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""The config search finds the checkout's own config/ first."""
from pathlib import Path

from icepowertrain_ros.paths import config_dir_candidates, find_config_path

REPO = Path(__file__).resolve().parent.parent


def test_checkout_config_comes_first(monkeypatch):
    monkeypatch.delenv('ICEPT_CONFIG_DIR', raising=False)
    assert config_dir_candidates()[0] == REPO / 'config'
    assert find_config_path('controllers.yaml') == REPO / 'config' / 'controllers.yaml'
