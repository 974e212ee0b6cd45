# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Vacuum-booster brake after Gerdes & Hedrick [29]: rest, step, release, run-out."""
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp
import yaml

from icepowertrain_ros.model import brake as B
from icepowertrain_ros.model.params import ParameterError, load_group

CONFIG = Path(__file__).resolve().parent.parent / 'config' / 'plant'
P_IDLE = 35e3          # idling intake manifold pressure [Pa]
MASS, G, R_W = 1200.0, 9.81, 0.29   # vehicle.yaml


def raw_section():
    with open(CONFIG / 'brake.yaml') as fh:
        return yaml.safe_load(fh)['brake']


@pytest.fixture(scope='module')
def bg():
    return load_group(B.BrakeParams, raw_section(), 'brake.yaml')


@pytest.fixture(scope='module')
def b(bg):
    return bg.as_tuple()


def run(b, f_pedal, p_m, y0, duration):
    sol = solve_ivp(lambda _, y: B.brake_derivatives(b, f_pedal, p_m, y[0], y[1]),
                    (0.0, duration), y0, method='Radau', rtol=1e-8, atol=[1.0, 1.0],
                    dense_output=True)
    assert sol.success
    return sol


def torque(b, sol, tt):
    return np.array([B.brake_torque_capacity(b, pw) for pw in sol.sol(tt)[1]])


def decel_g(torque_nm):
    return torque_nm / (R_W * MASS * G)


# ---------------------------------------------------------------- parameters

def test_missing_key_named():
    sec = raw_section()
    del sec['torque_gain']
    with pytest.raises(ParameterError, match='brake.torque_gain'):
        load_group(B.BrakeParams, sec, 'brake.yaml')


def test_wrong_unit_named():
    sec = raw_section()
    sec['atmospheric_pressure']['unit'] = 'bar'
    with pytest.raises(ParameterError, match='brake.atmospheric_pressure'):
        load_group(B.BrakeParams, sec, 'brake.yaml')


@pytest.mark.parametrize('key,value', [
    ('atmospheric_pressure', 1.0),       # bar instead of Pa
    ('master_cylinder_area', 3.87),      # cm^2 instead of m^2
    ('apply_volume', 1.0),               # litre instead of m^3
    ('wheel_compliance', -1e-12),
])
def test_bad_values_rejected(key, value):
    sec = raw_section()
    sec[key]['value'] = value
    with pytest.raises(ParameterError, match=f'brake.{key}'):
        load_group(B.BrakeParams, sec, 'brake.yaml')


# ---------------------------------------------------------------- at rest

@pytest.mark.parametrize('p_m', [P_IDLE, 8e4, 1.1e5], ids=['idle', 'part_load', 'start'])
def test_zero_pedal_no_torque_no_drift(b, p_m):
    y0 = B.brake_initial_state(b, p_m)
    assert y0 == (min(p_m, b.atmospheric_pressure), b.atmospheric_pressure)
    assert B.brake_derivatives(b, 0.0, p_m, *y0) == (0.0, 0.0)
    sol = run(b, 0.0, p_m, y0, 5.0)
    assert np.all(sol.y[1] == b.atmospheric_pressure)
    assert np.all(torque(b, sol, np.linspace(0, 5, 51)) == 0.0)


def test_small_pedal_force_below_return_spring_gives_no_pressure(b):
    f = 0.9 * (b.return_spring_force + b.valve_bias_force) / (b.servo_ratio * b.pedal_ratio)
    y0 = B.brake_initial_state(b, P_IDLE)
    sol = run(b, f, P_IDLE, y0, 2.0)
    assert B.brake_torque_capacity(b, sol.y[1, -1]) == pytest.approx(0.0, abs=1e-3)


# ---------------------------------------------------------------- step and release

@pytest.fixture(scope='module')
def step(b):
    y0 = B.brake_initial_state(b, P_IDLE)
    apply = run(b, 300.0, P_IDLE, y0, 1.5)
    release = run(b, 0.0, P_IDLE, apply.y[:, -1], 1.5)
    return apply, release


def test_step_300n_calibrated_capacity(b, step):
    apply, _ = step
    t_end = torque(b, apply, np.array([1.5]))[0]
    assert 0.6 <= decel_g(t_end) <= 0.8
    assert decel_g(t_end) == pytest.approx(0.70, abs=0.01)
    # steady state equals the hand calculation of the booster and master cylinder
    f_in = b.pedal_ratio * 300.0
    assist = (b.servo_ratio - 1.0) * f_in - b.valve_bias_force
    pa_hand = P_IDLE + assist / b.diaphragm_area
    pmc_hand = (f_in + assist - b.return_spring_force) / b.master_cylinder_area
    assert apply.y[0, -1] == pytest.approx(pa_hand, rel=1e-4)
    assert t_end == pytest.approx(b.torque_gain * pmc_hand, rel=1e-4)


def test_step_300n_time_constant(b, step):
    apply, _ = step
    tt = np.linspace(0.0, 1.5, 15001)
    tq = torque(b, apply, tt)
    final = tq[-1]
    t63 = tt[int(np.argmax(tq >= 0.63 * final))]
    t90 = tt[int(np.argmax(tq >= 0.90 * final))]
    assert 0.05 <= t63 <= 0.3
    assert t90 <= 0.3
    assert np.all(np.diff(tq) >= -1e-6 * final)    # no overshoot or ringing
    assert tq.max() <= final * (1 + 1e-6)


def test_release_returns_to_zero(b, step):
    _, release = step
    tt = np.linspace(0.0, 1.5, 15001)
    tq = torque(b, release, tt)
    assert tq[0] > 2000.0
    t10 = tt[int(np.argmax(tq <= 0.1 * tq[0]))]
    assert t10 <= 0.3
    assert tq[-1] < 1.0
    assert np.all(np.diff(tq) <= 1e-6 * tq[0])
    pa, pw = release.y[:, -1]
    assert pa == pytest.approx(P_IDLE, abs=50.0)                      # vented to vacuum
    assert pw == pytest.approx(b.atmospheric_pressure, abs=2e3)


def test_run_out_without_vacuum(b):
    """At a high manifold pressure the boost is limited by P_a = P_atm (natural coupling)."""
    p_m = 9e4
    sol = run(b, 300.0, p_m, B.brake_initial_state(b, p_m), 1.5)
    pa = sol.y[0, -1]
    assert pa == pytest.approx(b.atmospheric_pressure, abs=100.0)
    f_mc = (b.pedal_ratio * 300.0 + b.diaphragm_area * (b.atmospheric_pressure - p_m)
            - b.return_spring_force)
    assert B.brake_torque_capacity(b, sol.y[1, -1]) == pytest.approx(
        b.torque_gain * f_mc / b.master_cylinder_area, rel=1e-3)
    idle = run(b, 300.0, P_IDLE, B.brake_initial_state(b, P_IDLE), 1.5)
    assert B.brake_torque_capacity(b, sol.y[1, -1]) < B.brake_torque_capacity(b, idle.y[1, -1])


# ---------------------------------------------------------------- pieces

def test_torque_capacity_non_negative_linear(b):
    assert B.brake_torque_capacity(b, b.atmospheric_pressure) == 0.0
    assert B.brake_torque_capacity(b, 0.5 * b.atmospheric_pressure) == 0.0
    assert B.brake_torque_capacity(b, b.atmospheric_pressure + 1e6) == pytest.approx(
        b.torque_gain * 1e6)


def test_gas_orifice_flow(b):
    rt = B.GAS_CONSTANT_AIR * b.air_temperature
    cda, ptr = 1e-5, b.air_transition_pressure
    p_up = 1e5
    # odd, zero at zero drop, continuous at the linearisation threshold
    assert B.gas_orifice_mass_flow(cda, p_up, p_up, rt, ptr) == 0.0
    m = B.gas_orifice_mass_flow(cda, p_up, 6e4, rt, ptr)
    assert m > 0 and B.gas_orifice_mass_flow(cda, 6e4, p_up, rt, ptr) == -m
    below = B.gas_orifice_mass_flow(cda, p_up, p_up - ptr * (1 - 1e-9), rt, ptr)
    above = B.gas_orifice_mass_flow(cda, p_up, p_up - ptr * (1 + 1e-9), rt, ptr)
    assert below == pytest.approx(above, rel=1e-6)
    # choked: independent of the downstream pressure below the critical ratio
    choked = B.gas_orifice_mass_flow(cda, p_up, 0.3 * p_up, rt, ptr)
    assert B.gas_orifice_mass_flow(cda, p_up, 0.1 * p_up, rt, ptr) == pytest.approx(choked)
    assert choked == pytest.approx(cda * p_up * np.sqrt(1.4 / rt) * (2 / 2.4) ** 3, rel=1e-6)
    # monotonic in the pressure drop
    drops = np.linspace(0.0, p_up, 2001)
    flows = [B.gas_orifice_mass_flow(cda, p_up, p_up - d, rt, ptr) for d in drops]
    assert np.all(np.diff(flows) >= -1e-15)


def test_master_cylinder_pressure(b):
    p_v = P_IDLE
    pa = p_v + 1e4
    f_mc = b.pedal_ratio * 200.0 + b.diaphragm_area * 1e4 - b.return_spring_force
    assert B.master_cylinder_pressure(b, 200.0, P_IDLE, pa) == pytest.approx(
        b.atmospheric_pressure + f_mc / b.master_cylinder_area)
    assert B.master_cylinder_pressure(b, 0.0, P_IDLE, p_v) == b.atmospheric_pressure
    assert B.master_cylinder_pressure(b, -50.0, P_IDLE, p_v) == b.atmospheric_pressure
