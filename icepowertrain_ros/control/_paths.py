# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Kept for imports of the control layer: the search lives in icepowertrain_ros.paths."""
from icepowertrain_ros.paths import config_dir_candidates, find_config_path

__all__ = ['config_dir_candidates', 'find_config_path']
