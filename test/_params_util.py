# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Load one parameter section from config/plant for a unit test."""
from pathlib import Path

from icepowertrain_ros.model.params import load_group, read_yaml

PLANT_CONFIG = Path(__file__).resolve().parent.parent / 'config' / 'plant'


def load_section(cls, as_tuple=True):
    data = read_yaml(PLANT_CONFIG / f'{cls.SECTION}.yaml')
    group = load_group(cls, data[cls.SECTION], cls.SECTION)
    return group.as_tuple() if as_tuple else group
