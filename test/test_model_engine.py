# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Throttle actuator and mean value engine: steady states, signs, continuity."""
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from _params_util import load_section
from icepowertrain_ros.model import engine as E
from icepowertrain_ros.model import throttle_actuator as T

ACT = load_section(T.ThrottleActuatorParams)
ENG = load_section(E.EngineParams)


def settle_actuator(u_v, t_end=3.0):
    def rhs(t, y):
        return T.throttle_actuator_derivatives(ACT, u_v, y[0], y[1], y[2])
    sol = solve_ivp(rhs, (0, t_end), [0.0, 0.0, 0.0], method='Radau', rtol=1e-8, atol=1e-10)
    return sol


@pytest.mark.parametrize('u_v,alpha_deg', [(2.0, 11.0), (12.0, 90.0)])
def test_actuator_calibration_idle_and_wide_open(u_v, alpha_deg):
    # Section XI: 2 V is the idle input, 12 V the top of the range.
    assert math.degrees(T.steady_throttle_angle(ACT, u_v)) == pytest.approx(alpha_deg, abs=0.05)


@pytest.mark.parametrize('u_v', [0.0, 2.0, 2.5, 5.0, 8.0])
def test_actuator_settles_to_its_steady_angle(u_v):
    sol = settle_actuator(u_v)
    alpha = T.throttle_angle(ACT, sol.y[1, -1])
    expected = T.steady_throttle_angle(ACT, u_v)
    # 0 V rests on the closed stop (soft: a small penetration is allowed).
    assert alpha == pytest.approx(expected, abs=math.radians(0.5))
    assert abs(sol.y[2, -1]) < 1e-3  # at rest


def test_actuator_response_is_overdamped_and_a_few_tenths_of_a_second():
    sol = settle_actuator(5.0)
    alpha = T.throttle_angle(ACT, sol.y[1])
    final = alpha[-1]
    assert alpha.max() <= final * 1.01  # no overshoot
    t63 = sol.t[np.argmax(alpha >= 0.63 * final)]
    assert 0.03 < t63 < 0.5


def test_throttle_characteristic_is_continuous_at_saturation():
    arg_sat = (0.5 * math.pi + ENG.throttle_offset) / ENG.throttle_gain
    below = E.throttle_characteristic(ENG, arg_sat - 1e-9)
    above = E.throttle_characteristic(ENG, arg_sat + 1e-9)
    assert below == pytest.approx(1.0, abs=1e-8)
    assert above == 1.0
    assert math.degrees(arg_sat) == pytest.approx(79.46, abs=0.2)  # [4]


def test_throttle_flow_reverses_above_ambient_pressure():
    alpha = math.radians(30)
    assert E.throttle_mass_flow(ENG, alpha, 0.5 * ENG.ambient_pressure) > 0
    assert E.throttle_mass_flow(ENG, alpha, ENG.ambient_pressure) == pytest.approx(0.0, abs=1e-12)
    assert E.throttle_mass_flow(ENG, alpha, 1.1e5) < 0  # Table 3 start: P_e > P_0


def test_indicated_torque_is_proportional_to_manifold_pressure_and_finite_at_start():
    t1, _, _ = E.engine_torques(ENG, 5e4, 300.0)
    t2, _, _ = E.engine_torques(ENG, 1e5, 300.0)
    assert t2 == pytest.approx(2 * t1, rel=1e-6)
    # 1.5 L, eta_i 0.33: about 110-120 N m indicated at ambient pressure.
    assert 100 < t2 < 130


def test_friction_opposes_rotation_and_grows_with_speed():
    _, loss_lo, _ = E.engine_torques(ENG, 3e4, 80.0)
    _, loss_hi, _ = E.engine_torques(ENG, 3e4, 500.0)
    _, loss_neg, _ = E.engine_torques(ENG, 3e4, -80.0)
    assert 0 < loss_lo < loss_hi
    assert loss_neg == pytest.approx(-loss_lo, rel=0.05)
    _, loss_zero, _ = E.engine_torques(ENG, 3e4, 0.0)
    assert loss_zero == 0.0


def test_fuel_cut_above_rev_limit():
    t_below, _, _ = E.engine_torques(ENG, 9e4, ENG.rev_limit - 5 * ENG.rev_limit_band)
    t_above, _, _ = E.engine_torques(ENG, 9e4, ENG.rev_limit + 5 * ENG.rev_limit_band)
    assert t_above < 1e-3 * t_below


def test_engine_alone_idles_plausibly_at_the_idle_throttle():
    """Crank + manifold only (no converter load): 2 V -> 11 deg settles in 600-1200 rpm."""
    alpha = T.steady_throttle_angle(ACT, 2.0)
    j = ENG.crank_inertia

    def rhs(t, y):
        p_m, w = y
        _, _, t_net = E.engine_torques(ENG, p_m, w)
        return [E.manifold_pressure_derivative(ENG, alpha, p_m, w), t_net / j]
    sol = solve_ivp(rhs, (0, 20.0), [1.1e5, 0.01], method='Radau', rtol=1e-8, atol=[1.0, 1e-6])
    w_end = sol.y[1, -1]
    rpm = w_end * 60 / (2 * math.pi)
    assert 600 < rpm < 1200
    # ...and stays there: the last second moves by less than 0.5 %.
    w_prev = np.interp(19.0, sol.t, sol.y[1])
    assert abs(w_end - w_prev) < 5e-3 * w_end


def test_no_combustion_torque_at_standstill():
    t_ind, loss, net = E.engine_torques(ENG, 1e5, 0.0)
    assert t_ind == 0.0 and net == 0.0
    # ...but the paper's starter kick (Table 3: 0.01 rad/s) gives a net positive torque.
    assert E.engine_torques(ENG, 1.1e5, 0.01)[2] > 0.0


def test_a_kick_starts_the_engine_but_noise_does_not():
    j = ENG.crank_inertia
    for w0, starts in ((0.01, True), (1e-9, False)):
        def rhs(t, y):
            return [E.engine_torques(ENG, ENG.ambient_pressure, y[0])[2] / j]
        sol = solve_ivp(rhs, (0, 0.5), [w0], method='Radau', rtol=1e-8, atol=1e-14)
        assert (sol.y[0, -1] > 10.0) == starts
