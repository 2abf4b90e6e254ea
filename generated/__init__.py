# Generated from templates/package_init.py.jinja by `python -m derive generate`.
# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is stale.
# sympy 1.14.0, jinja2 3.1.6; symbolic inputs sha256 1b4321f0d13af9da
"""Numba kernels generated from the symbolic model in derive/ (installed as rollerwalk.generated).

single_support: Single support: one stance limb, the swing spring slack (L2 = L0).
    ss_rhs, ss_rhs_jacobian, ss_parameter_jacobian, ss_energy, ss_energy_parts, ss_events, ss_event_gradients, ss_event_parameter_gradients, ss_event_time_derivatives, ss_start_margins, ss_start_min_length, ss_actuation_rhs, ss_actuation_rhs_jacobian, ss_actuation_parameter_jacobian, ss_power
double_support: Double support: trailing limb states plus the leading limb's configuration, closed loop by Eq. 2.
    ds_rhs, ds_rhs_jacobian, ds_parameter_jacobian, ds_energy, ds_energy_parts, ds_events, ds_event_gradients, ds_event_parameter_gradients, ds_push_off_energy, ds_actuation_rhs, ds_actuation_rhs_jacobian, ds_actuation_parameter_jacobian, ds_power
flight: Flight: the mass flies ballistically, both limbs off the ground (running).
    fl_rhs, fl_rhs_jacobian, fl_parameter_jacobian, fl_energy, fl_energy_parts, fl_events, fl_event_gradients, fl_event_parameter_gradients, fl_event_time_derivatives
transitions: Reset maps at touchdown, lift-off and take-off, their Jacobians, the step length, the touchdown angle and the COP excursion.
    touchdown_reset, touchdown_reset_jacobian, touchdown_reset_parameter_jacobian, touchdown_reset_time_derivative, touchdown_step_length, touchdown_step_length_gradient, touchdown_step_length_parameter_gradient, touchdown_step_length_time_derivative, touchdown_angle, cop_excursion, liftoff_reset, liftoff_reset_jacobian, liftoff_reset_parameter_jacobian, takeoff_reset, takeoff_reset_jacobian, takeoff_reset_parameter_jacobian, landing_reset, landing_reset_jacobian, landing_reset_parameter_jacobian, landing_reset_time_derivative, landing_step_length, landing_step_length_gradient, landing_step_length_parameter_gradient, landing_step_length_time_derivative, upright_start
limb: Per-limb outputs: mass position and velocity, ground reaction, centre of pressure, roller centre.
    limb_outputs, limb_outputs_jacobian, limb_outputs_parameter_jacobian, limb_actuation_outputs, limb_actuation_outputs_jacobian, limb_actuation_outputs_parameter_jacobian, limb_trailing_offset_parameter_jacobian, limb_roller_centre, swing_limb_state, slack_length
"""
