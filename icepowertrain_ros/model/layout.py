# Copyright 2026 The icepowertrain_ros authors
# SPDX-License-Identifier: Apache-2.0
"""Names, units and indices of the plant's states, inputs, modes and outputs.

The state vector is the single source for the ROS message ``PlantState``, the
run logs and the plots (a test checks the message against this table).

Where the state set differs from the paper's 69 states (Section VIII, Fig. 1),
and why:
- The impeller runs with the crank (w_i = w_e, Section IV) and the sun with the
  turbine (w_sg = w_t, Section V-A): one speed each.
- Angles enter the model only through the twist of the three torsional dampers
  (TCC eq. 1b/1d, forward clutch eq. 20/21, reverse clutch eq. 21), so those
  three twists are the states instead of theta_i, theta_s, theta_t, theta_tcc,
  theta_fc, theta_rc (absolute angles are unobservable in the dynamics).
- The carrier speed (eq. 8) and the pulley radii (eq. 22) are algebraic and
  reported as outputs; the wheel turns with the secondary pulley (eq. 36).
- Added: the reduced-pressure line of the clutch solenoid supply, the DCV
  spring-chamber pressures, the brake booster apply-chamber and wheel-cylinder
  pressures, the vehicle's distance travelled.
"""

# (name, unit, description). Order defines the state vector.
STATES = (
    ('throttle_motor_current_a', 'A', 'throttle actuator armature current i_em (Table 3)'),
    ('throttle_motor_angle_rad', 'rad', 'throttle actuator motor shaft angle th_em (Table 3)'),
    ('throttle_motor_speed_rad_s', 'rad/s', 'throttle actuator motor shaft speed w_em (Table 3)'),
    ('manifold_pressure_pa', 'Pa', 'intake manifold pressure P_e (Table 3)'),
    ('engine_speed_rad_s', 'rad/s', 'crank = impeller speed w_e (Table 3)'),
    ('turbine_speed_rad_s', 'rad/s', 'turbine = sun gear speed w_t (eq. 1b, 15)'),
    ('stator_speed_rad_s', 'rad/s', 'stator speed w_s (eq. 1c)'),
    ('tc_fluid_velocity_m_s', 'm/s', 'relative fluid velocity v_tc (eq. 1e)'),
    ('tcc_speed_rad_s', 'rad/s', 'torque converter clutch plate speed w_tcc (eq. 1d)'),
    ('tcc_damper_twist_rad', 'rad', 'TCC damper twist theta_tcc - theta_t (eq. 1b, 1d)'),
    ('tcc_piston_pressure_pa', 'Pa', 'TCC piston chamber pressure P_tcp (eq. 4a)'),
    ('tcc_piston_position_m', 'm', 'TCC piston stroke s_tcp (Table 3)'),
    ('tcc_piston_velocity_m_s', 'm/s', 'TCC piston velocity v_tcp (eq. 4b)'),
    ('ring_speed_rad_s', 'rad/s', 'planetary ring gear speed w_rg (eq. 15)'),
    ('forward_clutch_speed_rad_s', 'rad/s', 'forward clutch body speed w_fc (eq. 21)'),
    ('forward_clutch_twist_rad', 'rad', 'forward clutch damper twist theta_sg - theta_fc (eq. 20, 21)'),
    ('reverse_clutch_speed_rad_s', 'rad/s', 'reverse clutch body speed w_rc (eq. 21)'),
    ('reverse_clutch_twist_rad', 'rad', 'reverse clutch damper twist theta_rc (eq. 20, 21)'),
    ('forward_piston_pressure_pa', 'Pa', 'forward clutch piston pressure P_fcp (eq. 4a)'),
    ('forward_piston_position_m', 'm', 'forward clutch piston stroke s_fcp (Table 3)'),
    ('forward_piston_velocity_m_s', 'm/s', 'forward clutch piston velocity v_fcp (eq. 4b)'),
    ('reverse_piston_pressure_pa', 'Pa', 'reverse clutch piston pressure P_rcp (eq. 4a)'),
    ('reverse_piston_position_m', 'm', 'reverse clutch piston stroke s_rcp (Table 3)'),
    ('reverse_piston_velocity_m_s', 'm/s', 'reverse clutch piston velocity v_rcp (eq. 4b)'),
    ('tcc_inflow_solenoid_current_a', 'A', 'TCC inflow solenoid current (Table 3)'),
    ('tcc_inflow_solenoid_position_m', 'm', 'TCC inflow solenoid armature stroke (Table 3)'),
    ('tcc_outflow_solenoid_current_a', 'A', 'TCC outflow solenoid current (Table 3)'),
    ('tcc_outflow_solenoid_position_m', 'm', 'TCC outflow solenoid armature stroke (Table 3)'),
    ('forward_inflow_solenoid_current_a', 'A', 'forward clutch inflow solenoid current (Table 3)'),
    ('forward_inflow_solenoid_position_m', 'm', 'forward clutch inflow solenoid stroke (Table 3)'),
    ('forward_outflow_solenoid_current_a', 'A', 'forward clutch outflow solenoid current (Table 3)'),
    ('forward_outflow_solenoid_position_m', 'm', 'forward clutch outflow solenoid stroke (Table 3)'),
    ('reverse_inflow_solenoid_current_a', 'A', 'reverse clutch inflow solenoid current (Table 3)'),
    ('reverse_inflow_solenoid_position_m', 'm', 'reverse clutch inflow solenoid stroke (Table 3)'),
    ('reverse_outflow_solenoid_current_a', 'A', 'reverse clutch outflow solenoid current (Table 3)'),
    ('reverse_outflow_solenoid_position_m', 'm', 'reverse clutch outflow solenoid stroke (Table 3)'),
    ('pump_pressure_pa', 'Pa', 'pump head (line) pressure P_pump (Table 3)'),
    ('reduced_pressure_pa', 'Pa', 'pressure-reducing valve outlet: clutch solenoid supply'),
    ('cvt_geometric_ratio', '-', 'CVT geometric ratio r_g = R_p / R_s (eq. 26)'),
    ('secondary_pulley_speed_rad_s', 'rad/s', 'CVT secondary pulley speed w_scvt (eq. 27, 36)'),
    ('primary_cylinder_pressure_pa', 'Pa', 'primary pulley cylinder pressure P_cyl_p (Table 3)'),
    ('secondary_cylinder_pressure_pa', 'Pa', 'secondary pulley cylinder pressure P_cyl_s (Table 3)'),
    ('primary_dcv_spool_position_m', 'm', 'primary DCV spool position s_dcv_p (Table 3)'),
    ('primary_dcv_spool_velocity_m_s', 'm/s', 'primary DCV spool velocity (Table 3)'),
    ('primary_dcv_left_current_a', 'A', 'primary DCV left (release) solenoid current (Table 3)'),
    ('primary_dcv_right_current_a', 'A', 'primary DCV right (fill) solenoid current (Table 3)'),
    ('primary_dcv_valve_pressure_pa', 'Pa', 'primary DCV valve chamber pressure (Fig. 13)'),
    ('primary_dcv_left_spring_pressure_pa', 'Pa', 'primary DCV left spring chamber pressure'),
    ('primary_dcv_right_spring_pressure_pa', 'Pa', 'primary DCV right spring chamber pressure'),
    ('secondary_dcv_spool_position_m', 'm', 'secondary DCV spool position s_dcv_s (Table 3)'),
    ('secondary_dcv_spool_velocity_m_s', 'm/s', 'secondary DCV spool velocity (Table 3)'),
    ('secondary_dcv_left_current_a', 'A', 'secondary DCV left (release) solenoid current'),
    ('secondary_dcv_right_current_a', 'A', 'secondary DCV right (fill) solenoid current'),
    ('secondary_dcv_valve_pressure_pa', 'Pa', 'secondary DCV valve chamber pressure (Fig. 13)'),
    ('secondary_dcv_left_spring_pressure_pa', 'Pa', 'secondary DCV left spring chamber pressure'),
    ('secondary_dcv_right_spring_pressure_pa', 'Pa', 'secondary DCV right spring chamber pressure'),
    ('brake_apply_pressure_pa', 'Pa', 'vacuum booster apply chamber pressure ([29])'),
    ('brake_wheel_pressure_pa', 'Pa', 'brake wheel cylinder pressure ([29])'),
    ('vehicle_speed_m_s', 'm/s', 'longitudinal vehicle speed v_x (eq. 35)'),
    ('distance_m', 'm', 'distance travelled'),
)

(I_EM, TH_EM, W_EM, P_MAN, W_E, W_T, W_S, V_TC, W_TCC, TH_TCC,
 P_TCP, S_TCP, V_TCP, W_RG, W_FC, TH_FC, W_RC, TH_RC,
 P_FCP, S_FCP, V_FCP, P_RCP, S_RCP, V_RCP,
 I_TCC_IN, S_TCC_IN, I_TCC_OUT, S_TCC_OUT, I_FC_IN, S_FC_IN, I_FC_OUT, S_FC_OUT,
 I_RC_IN, S_RC_IN, I_RC_OUT, S_RC_OUT,
 P_PUMP, P_RED, R_G, W_SCVT, P_CYL_P, P_CYL_S,
 S_DCVP, V_DCVP, IL_DCVP, IR_DCVP, PV_DCVP, PL_DCVP, PR_DCVP,
 S_DCVS, V_DCVS, IL_DCVS, IR_DCVS, PV_DCVS, PL_DCVS, PR_DCVS,
 P_BRK_APPLY, P_BRK_WHEEL, V_X, X_DIST) = range(60)

N_STATES = len(STATES)
STATE_NAMES = tuple(s[0] for s in STATES)

# Plant inputs held over each control interval: the paper's 11 voltages + brake.
INPUTS = (
    ('throttle_voltage_v', 'V', 'engine throttle actuator', 0.0, 12.0),
    ('tcc_inflow_voltage_v', 'V', 'TCC inflow solenoid', 0.0, 12.0),
    ('tcc_outflow_voltage_v', 'V', 'TCC outflow solenoid', 0.0, 12.0),
    ('forward_inflow_voltage_v', 'V', 'forward clutch inflow solenoid', 0.0, 12.0),
    ('forward_outflow_voltage_v', 'V', 'forward clutch outflow solenoid', 0.0, 12.0),
    ('reverse_inflow_voltage_v', 'V', 'reverse clutch inflow solenoid', 0.0, 12.0),
    ('reverse_outflow_voltage_v', 'V', 'reverse clutch outflow solenoid', 0.0, 12.0),
    ('primary_left_voltage_v', 'V', 'primary DCV left (release) solenoid', 0.0, 12.0),
    ('primary_right_voltage_v', 'V', 'primary DCV right (fill) solenoid', 0.0, 12.0),
    ('secondary_left_voltage_v', 'V', 'secondary DCV left (release) solenoid', 0.0, 12.0),
    ('secondary_right_voltage_v', 'V', 'secondary DCV right (fill) solenoid', 0.0, 12.0),
    ('brake_force_n', 'N', 'brake pedal force', 0.0, 2000.0),
)
(U_THROTTLE, U_TCC_IN, U_TCC_OUT, U_FC_IN, U_FC_OUT, U_RC_IN, U_RC_OUT,
 U_DCVP_L, U_DCVP_R, U_DCVS_L, U_DCVS_R, U_BRAKE) = range(12)
N_INPUTS = len(INPUTS)
INPUT_NAMES = tuple(i[0] for i in INPUTS)

# Discrete modes (0/1 each), switched only at located events.
MODES = (
    ('tcc_locked', 'TCC plate stuck to the impeller (eq. 2)'),
    ('forward_clutch_locked', 'forward clutch body stuck to the ring gear (eq. 20, stick)'),
    ('reverse_clutch_locked', 'reverse clutch body stuck to the ring gear (eq. 20, stick)'),
    ('stator_locked', 'stator held by its one-way clutch (w_s = 0)'),
    ('wheel_held', 'wheels held at rest by the brake (static friction)'),
)
M_TCC, M_FC, M_RC, M_STATOR, M_WHEEL = range(5)
N_MODES = len(MODES)
MODE_NAMES = tuple(m[0] for m in MODES)

# Derived quantities published with the state (what people plot).
OUTPUTS = (
    ('throttle_angle_rad', 'rad', 'throttle plate angle alpha_e'),
    ('engine_torque_nm', 'N m', 'net engine torque (indicated - friction - pumping)'),
    ('pump_torque_nm', 'N m', 'hydraulic pump load on the engine'),
    ('impeller_torque_nm', 'N m', 'fluid torque on the impeller tau_i0'),
    ('turbine_torque_nm', 'N m', 'fluid torque on the turbine tau_t0'),
    ('stator_torque_nm', 'N m', 'stator reaction torque'),
    ('tc_speed_ratio', '-', 'torque converter speed ratio w_t / w_e'),
    ('tc_torque_ratio', '-', 'torque converter torque ratio tau_t0 / tau_i0 (1 while locked)'),
    ('tcc_torque_nm', 'N m', 'torque through the TCC friction (eq. 3)'),
    ('tcc_normal_force_n', 'N', 'TCC plate normal force'),
    ('forward_clutch_torque_nm', 'N m', 'forward clutch friction torque'),
    ('forward_clutch_normal_force_n', 'N', 'forward clutch normal force'),
    ('reverse_clutch_torque_nm', 'N m', 'reverse clutch friction torque'),
    ('reverse_clutch_normal_force_n', 'N', 'reverse clutch normal force'),
    ('sun_speed_rad_s', 'rad/s', 'sun gear speed (= turbine)'),
    ('carrier_speed_rad_s', 'rad/s', 'carrier = CVT primary pulley speed (eq. 8)'),
    ('primary_radius_m', 'm', 'CVT primary running radius R_p (eq. 22)'),
    ('secondary_radius_m', 'm', 'CVT secondary running radius R_s (eq. 22)'),
    ('cvt_speed_ratio', '-', 'CVT speed ratio r_s = w_s / w_p'),
    ('cvt_slip', '-', 'CVT relative slip v_cvt (fraction)'),
    ('cvt_traction_coefficient', '-', 'mu_cvt (eq. 28)'),
    ('cvt_equilibrium_force_ratio', '-', 'kappa_cvt (eq. 29)'),
    ('primary_clamping_force_n', 'N', 'F_p (eq. 24)'),
    ('secondary_clamping_force_n', 'N', 'F_s (eq. 24)'),
    ('primary_belt_torque_nm', 'N m', 'belt torque on the primary tau_p (eq. 27)'),
    ('wheel_speed_rad_s', 'rad/s', 'wheel speed w_w = r_d w_scvt (eq. 36)'),
    ('tyre_slip', '-', 'longitudinal tyre slip (eq. 37, regularised)'),
    ('tractive_force_n', 'N', 'tyre longitudinal force F_x'),
    ('brake_torque_nm', 'N m', 'brake torque at the wheels'),
    ('brake_capacity_nm', 'N m', 'brake torque capacity at the wheels'),
    ('primary_dcv_mode', '-', 'primary DCV mode 0..8 (Table 2 order)'),
    ('secondary_dcv_mode', '-', 'secondary DCV mode 0..8 (Table 2 order)'),
)
N_OUTPUTS = len(OUTPUTS)
OUTPUT_NAMES = tuple(o[0] for o in OUTPUTS)
(Y_ALPHA, Y_T_ENG, Y_T_PUMP, Y_T_IMP, Y_T_TURB, Y_T_STAT, Y_TC_SR, Y_TC_TR,
 Y_T_TCC, Y_FN_TCC, Y_T_FC, Y_FN_FC, Y_T_RC, Y_FN_RC, Y_W_SUN, Y_W_C,
 Y_R_P, Y_R_S, Y_CVT_SR, Y_CVT_SLIP, Y_MU_CVT, Y_KAPPA, Y_F_P, Y_F_S, Y_TAU_P,
 Y_W_WHEEL, Y_TYRE_SLIP, Y_F_X, Y_T_BRAKE, Y_BRAKE_CAP, Y_DCVP_MODE, Y_DCVS_MODE) = range(32)


def state_index(name):
    """Index of a state by name (ValueError naming it if unknown)."""
    try:
        return STATE_NAMES.index(name)
    except ValueError:
        raise ValueError(f'unknown state {name!r}') from None
