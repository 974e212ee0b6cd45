# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Hrovat torque converter: steady-state characteristics and the loop's energy balance."""
import math

import pytest
from scipy.optimize import brentq

from _params_util import load_section
from icepowertrain_ros.model import torque_converter as TC

P = load_section(TC.TorqueConverterParams)
W_I = 2000 * 2 * math.pi / 60


def steady(sr, w_i=W_I):
    """Steady flow (dv/dt = 0 with steady speeds): root of f_tc; stator held if reacting."""
    w_t = sr * w_i
    v = brentq(lambda v: TC.loop_head(P, w_i, w_t, 0.0, v), 1e-9, 100.0)
    return v, TC.fluid_torques(P, w_i, w_t, 0.0, v)


def test_stall_torque_ratio_is_that_of_an_automotive_converter():
    _v, (t_i, t_t, t_s) = steady(0.0)
    # Hrovat & Tobler's converter and production units: stall torque ratio 1.8-2.5.
    assert 1.8 <= t_t / t_i <= 2.5
    # Capacity factor K = N / sqrt(T_p) of a compact-car unit: 150-220 rpm/sqrt(N m).
    k = 2000 / math.sqrt(t_i)
    assert 150 < k < 220


def test_torque_ratio_falls_with_speed_ratio_and_reaches_one_at_coupling():
    ratios = []
    for sr in (0.0, 0.3, 0.6, 0.8):
        _v, (t_i, t_t, _t_s) = steady(sr)
        ratios.append(t_t / t_i)
    assert all(a > b for a, b in zip(ratios, ratios[1:]))
    # Coupling point: the stator reaction tau_s0 vanishes, and then TR = 1 exactly.
    sr_c = brentq(lambda sr: steady(sr)[1][2], 0.5, 0.99)
    _v, (t_i, t_t, t_s) = steady(sr_c)
    assert t_t / t_i == pytest.approx(1.0, abs=1e-9)
    assert 0.75 < sr_c < 0.95


def test_steady_state_torques_balance():
    for sr in (0.0, 0.5, 0.8):
        _v, (t_i, t_t, t_s) = steady(sr)
        assert t_i - t_t + t_s == pytest.approx(0.0, abs=1e-9 * abs(t_t))


@pytest.mark.parametrize('w', [(200.0, 50.0, 0.0, 8.0), (150.0, 140.0, 30.0, 2.0),
                               (80.0, 100.0, -5.0, -1.0), (0.0, 0.0, 0.0, 0.5)])
def test_loop_equation_is_the_energy_balance(w):
    """tau_i0 w_i - tau_t0 w_t + tau_s0 w_s = rho A v (f_tc + P_L / rho) (power check)."""
    w_i, w_t, w_s, v = w
    t_i, t_t, t_s = TC.fluid_torques(P, w_i, w_t, w_s, v)
    lhs = t_i * w_i - t_t * w_t + t_s * w_s
    rhs = P.fluid_density * P.flow_area * v * TC.ideal_head(P, w_i, w_t, w_s, v)
    assert lhs == pytest.approx(rhs, rel=1e-9, abs=1e-9)


def test_losses_always_oppose_the_through_flow():
    for v in (-3.0, -0.1, 0.1, 3.0):
        assert TC.loss_head(P, 150.0, 60.0, 10.0, v) * v > 0
    assert TC.loss_head(P, 150.0, 60.0, 10.0, 0.0) == 0.0
