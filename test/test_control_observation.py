# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Observation / command dataclasses of the control layer."""
import dataclasses

import pytest

from icepowertrain_ros.control.observation import (
    ClutchState, ClutchVoltages, DcvVoltages, DriverInput, GearMode, OBSERVATION_FIELDS,
    PlantObservation, TccVoltages)

BASE = {
    'sim_time_s': 1.5, 'throttle_angle_rad': 0.3, 'vehicle_speed_m_s': 4.0,
    'engine_speed_rad_s': 150.0, 'cvt_geometric_ratio': 0.4352,
    'primary_radius_m': 0.03623, 'secondary_radius_m': 0.08325,
    'primary_cylinder_pressure_pa': 2.64e6, 'secondary_cylinder_pressure_pa': 3.0e6,
    'carrier_speed_rad_s': 120.0,
    'tcc_state': 0, 'forward_clutch_state': 1, 'reverse_clutch_state': 2,
}


def test_field_names_and_order_are_the_documented_ones():
    assert OBSERVATION_FIELDS == (
        'sim_time_s', 'throttle_angle_rad', 'vehicle_speed_m_s', 'engine_speed_rad_s',
        'cvt_geometric_ratio', 'primary_radius_m', 'secondary_radius_m',
        'primary_cylinder_pressure_pa', 'secondary_cylinder_pressure_pa', 'carrier_speed_rad_s',
        'tcc_state', 'forward_clutch_state', 'reverse_clutch_state')
    assert tuple(f.name for f in dataclasses.fields(PlantObservation)) == OBSERVATION_FIELDS


def test_enum_numbers_match_the_message_constants():
    assert (ClutchState.OPEN, ClutchState.SLIPPING, ClutchState.LOCKED) == (0, 1, 2)
    assert (GearMode.NEUTRAL, GearMode.DRIVE, GearMode.REVERSE) == (0, 1, 2)


def test_from_mapping_converts_states_and_ignores_extra_keys():
    obs = PlantObservation.from_mapping({**BASE, 'header': 'x', 'engine_torque_nm': 12.0})
    assert obs.tcc_state is ClutchState.OPEN
    assert obs.forward_clutch_state is ClutchState.SLIPPING
    assert obs.reverse_clutch_state is ClutchState.LOCKED
    assert obs.cvt_geometric_ratio == 0.4352
    assert isinstance(obs.sim_time_s, float)


def test_from_mapping_missing_key_names_it():
    m = dict(BASE)
    del m['secondary_radius_m']
    with pytest.raises(ValueError, match='secondary_radius_m'):
        PlantObservation.from_mapping(m)


@pytest.mark.parametrize('key,value', [
    ('tcc_state', 3), ('forward_clutch_state', -1), ('reverse_clutch_state', 1.5),
    ('tcc_state', 'LOCKED'), ('vehicle_speed_m_s', float('nan')),
    ('primary_radius_m', 'wide'), ('engine_speed_rad_s', None),
])
def test_from_mapping_rejects_bad_values_naming_the_key(key, value):
    with pytest.raises(ValueError, match=key):
        PlantObservation.from_mapping({**BASE, key: value})


def test_from_mapping_rejects_non_mapping():
    with pytest.raises(ValueError):
        PlantObservation.from_mapping([1, 2, 3])


def test_dataclasses_are_frozen():
    obs = PlantObservation.from_mapping(BASE)
    with pytest.raises(dataclasses.FrozenInstanceError):
        obs.sim_time_s = 2.0
    for value in (DriverInput(5.0, 0.0, GearMode.DRIVE), DcvVoltages(0, 0, 0, 0),
                  TccVoltages(0, 0), ClutchVoltages(0, 0, 0, 0)):
        with pytest.raises(dataclasses.FrozenInstanceError):
            setattr(value, dataclasses.fields(value)[0].name, 1.0)


def test_driver_input_normalises_gear():
    d = DriverInput(5, 0, 2)
    assert d.gear_request is GearMode.REVERSE
    assert d.throttle_voltage_v == 5.0
    with pytest.raises(ValueError):
        DriverInput(5.0, 0.0, 7)
