# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""3/3 proportional DCV: Table 2 modes, eq. (31)-(34), spool and chamber dynamics."""
import copy
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from icepowertrain_ros.model import dcv
from icepowertrain_ros.model.hydraulics import HydraulicsParams
from icepowertrain_ros.model.params import ParameterError, load_group, read_yaml
from icepowertrain_ros.model.solenoid import DcvSolenoidParams

CONFIG = Path(__file__).resolve().parent.parent / 'config' / 'plant'
MM = 1e-3
AREA_NAMES = ('A_C', 'A_P', 'A_T', 'A_Pspr', 'A_Tspr')
# which alpha of dcv_alphas() (a11, a12, a2, a3, a4, a5) each partial mode uses
ALPHAS_IN_MODE = {1: (0, 4), 3: (3,), 5: (2,), 7: (1, 5)}
ATOL = [1e-9, 1e-6, 1e-6, 1e-6, 1.0, 1.0, 1.0]


def raw(name):
    """One section of our own YAML file ``<name>.yaml``."""
    return read_yaml(CONFIG / f'{name}.yaml')[name]


def load_dcv(section=None):
    return load_group(dcv.DcvParams, raw('dcv') if section is None else section, 'dcv.yaml')


@pytest.fixture(scope='module')
def D():
    return load_dcv()


@pytest.fixture(scope='module')
def d(D):
    return D.as_tuple()


@pytest.fixture(scope='module')
def h():
    return load_group(HydraulicsParams, raw('hydraulics'), 'hydraulics.yaml').as_tuple()


@pytest.fixture(scope='module')
def sp():
    return load_group(DcvSolenoidParams, raw('dcv_solenoid'), 'dcv_solenoid.yaml').as_tuple()


def areas(d, s):
    return np.array(dcv.dcv_areas(d, s))


# ---------------------------------------------------------------- geometry

def test_boundaries_and_hold_centre_match_table3(d):
    b = np.array(dcv.dcv_mode_boundaries(d))
    assert len(b) == 8
    assert np.all(np.diff(b) > 0.0)
    assert b / MM == pytest.approx([20, 21, 22, 23, 24, 25, 26, 27], abs=1e-9)
    assert dcv.dcv_hold_centre(d) == pytest.approx(23.5 * MM)          # Table 3
    assert dcv.dcv_initial_state(d, 2.64e6)[0] == pytest.approx(23.5 * MM)
    assert 0.5 * (b[3] + b[4]) == pytest.approx(dcv.dcv_hold_centre(d))
    # (30a), (30b)
    lv = dcv.dcv_valve_length(d)
    assert lv > 2 * d.land_length + 2 * d.land_length + d.port_width
    assert d.rod_length > d.land_length


def test_mode_sweep_gives_the_nine_modes_in_order(d):
    s = np.linspace(18.0, 29.0, 110001) * MM
    modes = [dcv.dcv_mode(d, x) for x in s]
    order = [m for k, m in enumerate(modes) if k == 0 or m != modes[k - 1]]
    assert order == list(range(9))
    assert [dcv.MODE_NAMES[m] for m in order] == \
        ['H1+', 'R1+', 'R0', 'R1', 'H0', 'F1', 'F0', 'F1-', 'H1-']


def test_mode_at_the_boundaries_follows_table2_inequalities(d):
    b = dcv.dcv_mode_boundaries(d)
    # [b0, b1) R1+, [b1, b2) R0, [b2, b3) R1, [b3, b4] H0, (b4, b5] F1, ... (b6, b7] F1-
    assert [dcv.dcv_mode(d, x) for x in b] == [1, 2, 3, 4, 4, 5, 6, 7]
    assert dcv.dcv_mode(d, math.nextafter(b[0], -1.0)) == 0
    assert dcv.dcv_mode(d, math.nextafter(b[7], 1.0)) == 8


def test_each_alpha_stays_in_unit_interval_inside_its_mode(d):
    for s in np.linspace(19.5, 27.5, 80001) * MM:
        m = dcv.dcv_mode(d, s)
        al = dcv.dcv_alphas(d, s)
        for k in ALPHAS_IN_MODE.get(m, ()):
            assert -1e-9 <= al[k] <= 1.0 + 1e-9, (dcv.MODE_NAMES[m], k, s)


@pytest.mark.parametrize('k', range(8))
def test_all_areas_continuous_across_every_mode_boundary(d, k):
    b = dcv.dcv_mode_boundaries(d)[k]
    below, above = areas(d, b - 1e-12), areas(d, b + 1e-12)
    at = areas(d, b)
    for n in range(5):
        assert abs(above[n] - below[n]) < 1e-12, (AREA_NAMES[n], k)
        assert abs(at[n] - below[n]) < 1e-12, (AREA_NAMES[n], k)


def test_areas_are_lipschitz_over_the_whole_travel(d):
    s = np.linspace(15.0, 32.0, 170001) * MM
    a = np.array([dcv.dcv_areas(d, x) for x in s])
    ds = s[1] - s[0]
    lip = dcv.port_area(d) / d.port_width
    assert np.max(np.abs(np.diff(a, axis=0))) <= lip * ds * (1 + 1e-6) + 1e-18
    assert a.min() >= 0.0 and a.max() <= dcv.port_area(d) * (1 + 1e-12)


def test_hold_blocks_pump_and_tank(d):
    ap = dcv.port_area(d)
    b = dcv.dcv_mode_boundaries(d)
    for s in np.linspace(b[3], b[4], 101):
        a_c, a_p, a_t, a_ps, a_ts = dcv.dcv_areas(d, s)
        assert a_p == 0.0 and a_t == 0.0 and a_ps == 0.0 and a_ts == 0.0
        assert a_c == ap


def test_fill_connects_pump_release_connects_tank(d):
    ap = dcv.port_area(d)
    a_c, a_p, a_t, a_ps, a_ts = dcv.dcv_areas(d, 25.5 * MM)     # F0
    assert (a_c, a_p, a_t, a_ps, a_ts) == (ap, ap, 0.0, 0.0, 0.0)
    a_c, a_p, a_t, a_ps, a_ts = dcv.dcv_areas(d, 21.5 * MM)     # R0
    assert (a_c, a_p, a_t, a_ps, a_ts) == (ap, 0.0, ap, 0.0, 0.0)
    # partial modes open linearly over one port width
    assert dcv.dcv_areas(d, 24.25 * MM)[1] == pytest.approx(0.25 * ap)   # F1
    assert dcv.dcv_areas(d, 22.25 * MM)[2] == pytest.approx(0.75 * ap)   # R1
    # secondary-flow modes: + pump into the left spring chamber, - right chamber to tank
    a = dcv.dcv_areas(d, 19.0 * MM)                                      # H1+
    assert (a[0], a[1], a[2], a[3], a[4]) == (0.0, 0.0, ap, ap, 0.0)
    a = dcv.dcv_areas(d, 28.0 * MM)                                      # H1-
    assert (a[0], a[1], a[2], a[3], a[4]) == (0.0, ap, 0.0, 0.0, ap)


def test_valve_is_mirror_symmetric_about_hold_centre(d):
    sc = dcv.dcv_hold_centre(d)
    for x in np.linspace(0.01, 4.9, 97) * MM:
        if any(abs(abs(x) - abs(bb - sc)) < 1e-9 for bb in dcv.dcv_mode_boundaries(d)):
            continue
        a_c, a_p, a_t, a_ps, a_ts = dcv.dcv_areas(d, sc + x)
        m_c, m_p, m_t, m_ps, m_ts = dcv.dcv_areas(d, sc - x)
        assert a_c == pytest.approx(m_c, abs=1e-15)
        assert a_p == pytest.approx(m_t, abs=1e-15)
        assert a_ts == pytest.approx(m_ps, abs=1e-15)


def test_port_leakage_and_volumes_hand_calculation(d):
    dv = 8.0e-3 + 2 * 5e-6
    assert dcv.port_area(d) == pytest.approx(math.pi * dv * 1e-3)                      # (32)
    assert dcv.leakage_area(d) == pytest.approx(math.pi / 4 * (dv ** 2 - 8e-3 ** 2))    # (33)
    v_port, v_valve, v_r, v_l = dcv.dcv_volumes(d, 23.5 * MM)
    assert v_port == pytest.approx(math.pi / 4 * (12e-3 ** 2 - dv ** 2) * 1e-3)         # (34a)
    assert v_valve == pytest.approx(math.pi / 4 * (dv ** 2 - 4e-3 ** 2) * 6e-3
                                    + math.pi / 2 * (dv ** 2 - 8e-3 ** 2) * 4e-3)      # (34b)
    base = math.pi / 4 * (dv ** 2 - 3e-3 ** 2) * 26.5e-3
    assert v_r == pytest.approx(base) and v_l == pytest.approx(base)                    # (34c, d)
    # beyond L_spr the right spring chamber grows, below 20.5 mm the left one does
    assert dcv.dcv_volumes(d, 27.5 * MM)[2] == pytest.approx(base + math.pi / 4 * dv ** 2 * 1e-3)
    assert dcv.dcv_volumes(d, 19.5 * MM)[3] == pytest.approx(base + math.pi / 4 * dv ** 2 * 1e-3)


# ---------------------------------------------------------------- dynamics

def rhs(d, h, sp, ul, ur, ps, pc):
    def f(t, y):
        return dcv.dcv_derivatives(d, h, sp, *y, ps, pc, ul, ur)[:7]
    return f


def integrate(d, h, sp, y0, ul, ur, ps, pc, t_end):
    sol = solve_ivp(rhs(d, h, sp, ul, ur, ps, pc), (0.0, t_end), list(y0), method='Radau',
                    rtol=1e-6, atol=ATOL, dense_output=True)
    assert sol.success
    return sol


def test_initial_state_is_an_equilibrium(d, h, sp):
    pc = 2.64e6
    y0 = dcv.dcv_initial_state(d, pc)
    out = dcv.dcv_derivatives(d, h, sp, *y0, 5e6, pc, 0.0, 0.0)
    assert out[0] == 0.0 and out[1] == pytest.approx(0.0, abs=1e-9)
    assert out[2] == 0.0 and out[3] == 0.0
    assert abs(out[7]) < 1e-10 and abs(out[8]) < 1e-10       # only closed-port leakage
    # pressure rates only from the 1e-12 m^2 closed-port leakage: net flows < 1e-10 m^3/s
    v_port, v_valve, v_r, v_l = dcv.dcv_volumes(d, y0[0])
    assert abs(out[4]) * (v_port + v_valve) / h.bulk_modulus < 1e-10
    assert abs(out[5]) * v_l / h.bulk_modulus < 1e-10
    assert abs(out[6]) * v_r / h.bulk_modulus < 1e-10


def test_right_solenoid_fills_then_spool_returns_to_hold(d, h, sp):
    ps, pc = 5e6, 2e6
    sol = integrate(d, h, sp, dcv.dcv_initial_state(d, pc), 0.0, 10.0, ps, pc, 0.1)
    y = sol.y[:, -1]
    assert dcv.MODE_NAMES[dcv.dcv_mode(d, y[0])] in ('F1', 'F0')
    t = np.linspace(0.0, 0.1, 2001)
    t_fill = t[np.argmax(sol.sol(t)[0] > dcv.dcv_mode_boundaries(d)[4])]
    assert t_fill < 0.02                                      # pump port opens within ms
    out = dcv.dcv_derivatives(d, h, sp, *y, ps, pc, 0.0, 10.0)
    q_cyl, q_sup = out[7], out[8]
    assert q_cyl > 5e-6     # fills the cylinder (limited by the cylinder-line restrictor)
    assert pc < y[4] < ps                                     # valve chamber between
    assert q_sup == pytest.approx(q_cyl, rel=1e-3)            # steady: what goes in comes out
    # 0 V on both: back to the hold centre, never visiting a release mode
    back = integrate(d, h, sp, y, 0.0, 0.0, ps, pc, 0.2)
    s = back.sol(np.linspace(0.0, 0.2, 4001))[0]
    assert s.min() > dcv.dcv_mode_boundaries(d)[3]
    assert back.y[0, -1] == pytest.approx(dcv.dcv_hold_centre(d), abs=1e-6)
    assert dcv.dcv_mode(d, back.y[0, -1]) == 4
    out = dcv.dcv_derivatives(d, h, sp, *back.y[:, -1], ps, pc, 0.0, 0.0)
    assert abs(out[7]) < 1e-8                                 # hold: no cylinder flow


def test_left_solenoid_releases(d, h, sp):
    ps, pc = 5e6, 3e6
    sol = integrate(d, h, sp, dcv.dcv_initial_state(d, pc), 10.0, 0.0, ps, pc, 0.1)
    y = sol.y[:, -1]
    assert dcv.MODE_NAMES[dcv.dcv_mode(d, y[0])] in ('R1', 'R0')
    out = dcv.dcv_derivatives(d, h, sp, *y, ps, pc, 10.0, 0.0)
    assert out[7] < -5e-6   # drains the cylinder (limited by the cylinder-line restrictor)
    assert abs(out[8]) < 1e-9                                 # takes nothing from the pump
    assert h.tank_pressure < y[4] < pc


def test_fill_flow_reverses_when_cylinder_above_supply(d, h, sp):
    # a DCV is not a check valve: in F0 the flow follows the pressure difference
    y = [25.5 * MM, 0.0, 0.0, 1.25, 4e6, 4e6, 4e6]
    pv = dcv.dcv_valve_pressure_qs(d, h, y[0], y[5], y[6], 3e6, 4e6)
    y[4] = pv
    assert dcv.dcv_derivatives(d, h, sp, *y, 3e6, 4e6, 0.0, 10.0)[7] < 0.0


def test_quasi_static_valve_pressure_zeroes_net_inflow(d, h, sp):
    for s, ps, pc in [(23.5 * MM, 5e6, 3e6), (25.5 * MM, 5e6, 2e6), (24.3 * MM, 5e6, 1e6),
                      (21.5 * MM, 5e6, 3e6), (22.7 * MM, 2e6, 3e6)]:
        pv = dcv.dcv_valve_pressure_qs(d, h, s, pc, pc, ps, pc)
        assert min(h.tank_pressure, pc) <= pv <= max(ps, pc)
        dpv = dcv.dcv_derivatives(d, h, sp, s, 0.0, 0.0, 0.0, pv, pc, pc, ps, pc, 0.0, 0.0)[4]
        # net inflow = V/B dp/dt must vanish (to the 1e-3 Pa solver tolerance)
        v_ch = sum(dcv.dcv_volumes(d, s)[:2])
        assert abs(dpv * v_ch / h.bulk_modulus) < 1e-9
    # hold: the chamber sits at the cylinder pressure
    assert dcv.dcv_valve_pressure_qs(d, h, 23.5 * MM, 3e6, 3e6, 5e6, 3e6) == \
        pytest.approx(3e6, rel=1e-6)


def test_flow_force_tends_to_close_the_metering_edge(D, h, sp):
    y = [24.5 * MM, 0.0, 0.0, 0.0, 3e6, 3e6, 3e6]                # F1, half open
    with_ff = dcv.dcv_derivatives(D.as_tuple(), h, sp, *y, 5e6, 2e6, 0.0, 0.0)[1]
    d0 = D.replace(flow_force_factor=0.0).as_tuple()
    no_ff = dcv.dcv_derivatives(d0, h, sp, *y, 5e6, 2e6, 0.0, 0.0)[1]
    assert with_ff < no_ff < 0.0
    y = [22.5 * MM, 0.0, 0.0, 0.0, 2e6, 2e6, 2e6]                # R1, half open
    with_ff = dcv.dcv_derivatives(D.as_tuple(), h, sp, *y, 5e6, 3e6, 0.0, 0.0)[1]
    no_ff = dcv.dcv_derivatives(d0, h, sp, *y, 5e6, 3e6, 0.0, 0.0)[1]
    assert with_ff > no_ff > 0.0


def test_spool_is_pressure_balanced_over_the_working_stroke(d, h, sp):
    # (34c, d) volumes do not depend on s there: spring-chamber pressures exert no force
    for s in (21.5, 23.5, 25.5):
        a = dcv.dcv_derivatives(d, h, sp, s * MM, 0.0, 0.0, 0.0, 3e6, 1e5, 5e6, 5e6, 3e6,
                                0.0, 0.0)[1]
        b = dcv.dcv_derivatives(d, h, sp, s * MM, 0.0, 0.0, 0.0, 3e6, 5e6, 1e5, 5e6, 3e6,
                                0.0, 0.0)[1]
        assert a == b


def test_end_stops_restore(d, h, sp):
    s_min, s_max = dcv.dcv_stroke_limits(d)
    ps = pc = 3e6
    args = (0.0, 0.0, 0.0, pc, pc, pc, ps, pc, 0.0, 0.0)
    acc_in = dcv.dcv_derivatives(d, h, sp, s_max - 1e-5, *args)[1]
    acc_out = dcv.dcv_derivatives(d, h, sp, s_max + 1e-5, *args)[1]
    assert acc_out < acc_in < 0.0
    # 10 um into the stop versus 10 um short of it: stop spring plus centring spring
    assert acc_out - acc_in == pytest.approx(-(d.end_stop_stiffness * 1e-5
                                               + d.centring_stiffness * 2e-5) / d.spool_mass,
                                             rel=1e-6)
    assert dcv.dcv_derivatives(d, h, sp, s_min - 1e-5, *args)[1] > 0.0
    # the stops lie inside the full-flow modes R0 and F0
    assert dcv.dcv_mode(d, s_min) == 2 and dcv.dcv_mode(d, s_max) == 6


# ---------------------------------------------------------- parameter errors

def test_yaml_loads_with_sources():
    assert all(e['source'].strip() for e in raw('dcv').values())
    load_dcv()


def test_missing_key_is_named():
    sec = copy.deepcopy(raw('dcv'))
    del sec['rod_length']
    with pytest.raises(ParameterError, match='dcv.rod_length'):
        load_dcv(sec)


def test_wrong_unit_is_named():
    sec = copy.deepcopy(raw('dcv'))
    sec['port_width']['unit'] = 'mm'
    with pytest.raises(ParameterError, match='dcv.port_width'):
        load_dcv(sec)


@pytest.mark.parametrize('key, value', [
    ('spool_diameter', 8.0),          # mm instead of m
    ('spring_chamber_length', 26.5),  # mm instead of m
    ('spool_mass', 30.0),             # g instead of kg
    ('radial_clearance', 5.0),        # um instead of m
    ('spool_damping', -1.0),          # negative
])
def test_scale_mistakes_are_rejected(key, value):
    sec = copy.deepcopy(raw('dcv'))
    sec[key]['value'] = value
    with pytest.raises(ParameterError, match=f'dcv.{key}'):
        load_dcv(sec)


@pytest.mark.parametrize('rod', [5.0e-3, 7.0e-3, 4.0e-3, 8.0e-3])
def test_rod_length_outside_mode_existence_range_is_rejected(rod):
    sec = copy.deepcopy(raw('dcv'))
    sec['rod_length']['value'] = rod
    with pytest.raises(ParameterError, match='dcv.rod_length'):
        load_dcv(sec)


def test_inconsistent_diameters_are_rejected():
    sec = copy.deepcopy(raw('dcv'))
    sec['port_diameter']['value'] = 7e-3
    with pytest.raises(ParameterError, match='dcv.port_diameter'):
        load_dcv(sec)


@pytest.mark.parametrize('s_mm, v', [(23.5, 0.0), (24.4, 0.05), (22.3, -0.05), (20.3, -0.02),
                                     (26.7, 0.03), (28.0, 0.01), (19.0, -0.01)])
def test_volume_is_conserved_in_every_mode(d, h, sp, s_mm, v):
    # q_supply - q_cyl - q_tank = sum V_k/B dp_k/dt + sum dV_k/dt (valve + spring chambers)
    from icepowertrain_ros.model.hydraulics import orifice_flow_hyd
    s = s_mm * MM
    ps, pc, pv, pl, pr = 5e6, 2.5e6, 3.1e6, 2.2e6, 2.9e6
    out = dcv.dcv_derivatives(d, h, sp, s, v, 0.0, 0.0, pv, pl, pr, ps, pc, 0.0, 0.0)
    a_c, a_p, a_t, a_ps, a_ts = dcv.dcv_areas(d, s)
    fl = d.closed_port_leakage_area
    q_tank = orifice_flow_hyd(h, a_t + fl, pv, h.tank_pressure) \
        + orifice_flow_hyd(h, a_ts + fl, pr, h.tank_pressure)
    v_port, v_valve, v_r, v_l = dcv.dcv_volumes(d, s)
    e = 1e-7
    dvr = (dcv.dcv_volumes(d, s + e)[2] - dcv.dcv_volumes(d, s - e)[2]) / (2 * e)
    dvl = (dcv.dcv_volumes(d, s + e)[3] - dcv.dcv_volumes(d, s - e)[3]) / (2 * e)
    stored = ((v_port + v_valve) * out[4] + v_l * out[5] + v_r * out[6]) / h.bulk_modulus \
        + (dvr + dvl) * v
    assert out[8] - out[7] - q_tank == pytest.approx(stored, rel=1e-6, abs=1e-12)


def test_spring_chamber_work_is_consistent(d, h, sp):
    # in H1- the right spring chamber grows with s: its pressure pushes the spool
    # up with (P - P_tank) dV/ds and expanding it lowers the pressure at B/V dV/dt
    s, pr = 28.0 * MM, 3e6
    a_end = math.pi / 4 * dcv.dcv_bore_diameter(d) ** 2
    args = (0.0, 0.0, 2e6, 2e6, pr, 5e6, 2e6, 0.0, 0.0)
    base = dcv.dcv_derivatives(d, h, sp, s, 0.0, *args)
    moving = dcv.dcv_derivatives(d, h, sp, s, 0.01, *args)
    v_r = dcv.dcv_volumes(d, s)[2]
    assert moving[6] - base[6] == pytest.approx(-h.bulk_modulus / v_r * a_end * 0.01, rel=1e-9)
    lo = dcv.dcv_derivatives(d, h, sp, s, 0.0, 0.0, 0.0, 2e6, 2e6, h.tank_pressure, 5e6, 2e6,
                             0.0, 0.0)
    assert base[1] - lo[1] == pytest.approx((pr - h.tank_pressure) * a_end / d.spool_mass,
                                            rel=1e-9)
