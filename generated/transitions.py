# Generated from templates/kernels.py.jinja by `python -m derive generate`.
# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is stale.
# sympy 1.14.0, jinja2 3.1.6; symbolic inputs sha256 5ed36b2909fa7dab
"""Reset maps at touchdown, lift-off and take-off, their Jacobians, the step length, the touchdown angle and the COP excursion.

Each kernel reads flat float64 arrays (state ``x``, parameters ``p``, unknowns ``u``; index
constants in ``layout``; symbols and signs in docs/conventions.md) and either writes its
result into ``out`` or returns a float.  Kernels allocate
nothing, so they are compiled without numba's reference counting (``_nrt=False``).
"""

from math import cos, sin

from numba import njit


@njit(cache=True, error_model="numpy", _nrt=False)
def touchdown_reset(x, p, t, out):
    """Single-support state at touchdown (time t) -> double-support state.

    Implements: Fig. 2, touchdown (theta2 = -(Theta - omega t), L2 = L0).
    Derived by: derive.kernels.touchdown_reset (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: double-support state, shape (6,)
    Total ops: 1
    """
    # inputs
    theta = x[0]
    L = x[1]
    theta_dot = x[2]
    L_dot = x[3]
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    L0 = H - R  # spring slack length (m)
    Theta_td = Theta - omega*t  # swing-limb angle at time t (rad)
    # outputs
    out[0] = theta
    out[1] = L
    out[2] = theta_dot
    out[3] = L_dot
    out[4] = -Theta_td
    out[5] = L0


@njit(cache=True, error_model="numpy", _nrt=False)
def touchdown_reset_jacobian(x, p, t, out):
    """Jacobian of touchdown_reset with respect to the state.

    Implements: Fig. 2, touchdown (theta2 = -(Theta - omega t), L2 = L0), differentiated.
    Derived by: derive.kernels.touchdown_reset, differentiated (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (6, 4)
    Total ops: 0
    """
    # inputs
    # outputs
    out[0, 0] = 1
    out[0, 1] = 0
    out[0, 2] = 0
    out[0, 3] = 0
    out[1, 0] = 0
    out[1, 1] = 1
    out[1, 2] = 0
    out[1, 3] = 0
    out[2, 0] = 0
    out[2, 1] = 0
    out[2, 2] = 1
    out[2, 3] = 0
    out[3, 0] = 0
    out[3, 1] = 0
    out[3, 2] = 0
    out[3, 3] = 1
    out[4, 0] = 0
    out[4, 1] = 0
    out[4, 2] = 0
    out[4, 3] = 0
    out[5, 0] = 0
    out[5, 1] = 0
    out[5, 2] = 0
    out[5, 3] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def touchdown_reset_parameter_jacobian(x, p, t, out):
    """Jacobian of touchdown_reset with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.kernels.touchdown_reset, differentiated in the parameters (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (6, 7), column = layout SENS_*
    Total ops: 2
    """
    # inputs
    # outputs
    out[0, 0] = 0
    out[0, 1] = 0
    out[0, 2] = 0
    out[0, 3] = 0
    out[0, 4] = 0
    out[0, 5] = 0
    out[0, 6] = 0
    out[1, 0] = 0
    out[1, 1] = 0
    out[1, 2] = 0
    out[1, 3] = 0
    out[1, 4] = 0
    out[1, 5] = 0
    out[1, 6] = 0
    out[2, 0] = 0
    out[2, 1] = 0
    out[2, 2] = 0
    out[2, 3] = 0
    out[2, 4] = 0
    out[2, 5] = 0
    out[2, 6] = 0
    out[3, 0] = 0
    out[3, 1] = 0
    out[3, 2] = 0
    out[3, 3] = 0
    out[3, 4] = 0
    out[3, 5] = 0
    out[3, 6] = 0
    out[4, 0] = 0
    out[4, 1] = 0
    out[4, 2] = -1
    out[4, 3] = t
    out[4, 4] = 0
    out[4, 5] = 0
    out[4, 6] = 0
    out[5, 0] = -1
    out[5, 1] = 0
    out[5, 2] = 0
    out[5, 3] = 0
    out[5, 4] = 0
    out[5, 5] = 0
    out[5, 6] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def touchdown_reset_time_derivative(x, p, t, out):
    """Explicit time derivative of touchdown_reset.

    Implements: the saltation matrix's time term (retraction, derive/variants.py).
    Derived by: derive.kernels.touchdown_reset, differentiated in t (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (6,)
    Total ops: 0
    """
    # inputs
    omega = p[6]
    # outputs
    out[0] = 0
    out[1] = 0
    out[2] = 0
    out[3] = 0
    out[4] = omega
    out[5] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def touchdown_step_length(x, p, t):
    """Step length c2 - c1 (m) fixed at touchdown (time t).

    Implements: A.2 at touchdown (docs/conventions.md geometry).
    Derived by: derive.kernels.touchdown_step_length (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    returns: c2 - c1 (m)
    Total ops: 9
    """
    # inputs
    theta = x[0]
    L = x[1]
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    L0 = H - R  # spring slack length (m)
    Theta_td = Theta - omega*t  # swing-limb angle at time t (rad)
    # intermediate terms
    sin_Theta_td = sin(Theta_td)
    sin_theta = sin(theta)
    # outputs
    return L*sin_theta + L0*sin_Theta_td + R*Theta_td + R*theta


@njit(cache=True, error_model="numpy", _nrt=False)
def touchdown_step_length_gradient(x, p, t, out):
    """Gradient of touchdown_step_length with respect to the state.

    Implements: A.2 at touchdown (docs/conventions.md geometry), differentiated.
    Derived by: derive.kernels.touchdown_step_length, differentiated (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (4,)
    Total ops: 4
    """
    # inputs
    theta = x[0]
    L = x[1]
    R = p[3]
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    # outputs
    out[0] = L*cos_theta + R
    out[1] = sin_theta
    out[2] = 0
    out[3] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def touchdown_step_length_parameter_gradient(x, p, t, out):
    """Jacobian of touchdown_step_length with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.kernels.touchdown_step_length, differentiated in the parameters (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (7,), column = layout SENS_*
    Total ops: 21
    """
    # inputs
    theta = x[0]
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    # intermediate terms
    sin_Theta = sin(Theta)
    sin_omegat = sin(omega*t)
    cos_Theta = cos(Theta)
    cos_omegat = cos(omega*t)
    w0 = (H - R)*(cos_Theta*cos_omegat + sin_Theta*sin_omegat)
    # outputs
    out[0] = Theta + cos_Theta*sin_omegat - cos_omegat*sin_Theta - omega*t + theta
    out[1] = 0
    out[2] = R + w0
    out[3] = -R*t - t*w0
    out[4] = 0
    out[5] = 0
    out[6] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def touchdown_step_length_time_derivative(x, p, t):
    """Explicit time derivative of touchdown_step_length.

    Implements: the saltation matrix's time term (retraction, derive/variants.py).
    Derived by: derive.kernels.touchdown_step_length, differentiated in t (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    returns: d(touchdown_step_length)/dt
    Total ops: 5
    """
    # inputs
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    L0 = H - R  # spring slack length (m)
    Theta_td = Theta - omega*t  # swing-limb angle at time t (rad)
    # intermediate terms
    cos_Theta_td = cos(Theta_td)
    # outputs
    return -omega*(L0*cos_Theta_td + R)


@njit(cache=True, error_model="numpy", _nrt=False)
def touchdown_angle(p, t):
    """The landing limb's angle from the vertical at a touchdown at time t.

    Implements: Fig. 2, touchdown (theta2 = -(Theta - omega t)).
    Derived by: derive.kernels.touchdown_angle (docs/equations.md).
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: touchdown time, from the upright start of the half cycle (s)
    returns: Theta - omega t (rad)
    Total ops: 0
    """
    # inputs
    Theta = p[5]
    omega = p[6]
    Theta_td = Theta - omega*t  # swing-limb angle at time t (rad)
    # outputs
    return Theta_td


@njit(cache=True, error_model="numpy", _nrt=False)
def cop_excursion(p, theta, t):
    """COP excursion of one stance: the distance its contact point rolls from a touchdown at time t to its lift-off at angle theta.

    Implements: docs/conventions.md geometry and gait measures (x_cop = c + R theta).
    Derived by: derive.kernels.cop_excursion (docs/equations.md).
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    theta: the stance limb's angle at its lift-off (rad)
    t: touchdown time, from the upright start of the half cycle (s)
    returns: R (theta + Theta - omega t) (m)
    Total ops: 2
    """
    # inputs
    R = p[3]
    Theta = p[5]
    omega = p[6]
    Theta_td = Theta - omega*t  # swing-limb angle at time t (rad)
    # outputs
    return R*(Theta_td + theta)


@njit(cache=True, error_model="numpy", _nrt=False)
def liftoff_reset(x, p, out):
    """Double-support state at lift-off -> limb-2 single support.

    Implements: Eq. 2 (leading-limb rates).
    Derived by: derive.kernels.liftoff_reset (docs/equations.md).
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: single-support state, shape (4,)
    Total ops: 34
    """
    # inputs
    theta1 = x[0]
    L1 = x[1]
    theta1_dot = x[2]
    L1_dot = x[3]
    theta2 = x[4]
    L2 = x[5]
    R = p[3]
    # intermediate terms
    sin_theta1 = sin(theta1)
    sin_theta2 = sin(theta2)
    cos_theta1 = cos(theta1)
    cos_theta2 = cos(theta2)
    w0 = -cos_theta1*sin_theta2 + cos_theta2*sin_theta1
    w1 = R*cos_theta2
    w2 = 1/(L2 + w1)
    w3 = L1_dot*w2
    w4 = cos_theta1*cos_theta2 + sin_theta1*sin_theta2
    w5 = theta1_dot*w2
    # outputs
    out[0] = theta2
    out[1] = L2
    out[2] = w0*w3 + w5*(L1*w4 + w1)
    out[3] = w3*(L2*w4 + R*cos_theta1) - w5*(L1*L2*w0 + L1*R*sin_theta1 - L2*R*sin_theta2)


@njit(cache=True, error_model="numpy", _nrt=False)
def liftoff_reset_jacobian(x, p, out):
    """Jacobian of liftoff_reset with respect to the state.

    Implements: Eq. 2 (leading-limb rates), differentiated.
    Derived by: derive.kernels.liftoff_reset, differentiated (docs/equations.md).
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: shape (4, 6)
    Total ops: 83
    """
    # inputs
    theta1 = x[0]
    L1 = x[1]
    theta1_dot = x[2]
    L1_dot = x[3]
    theta2 = x[4]
    L2 = x[5]
    R = p[3]
    # intermediate terms
    sin_theta1 = sin(theta1)
    sin_theta2 = sin(theta2)
    cos_theta1 = cos(theta1)
    cos_theta2 = cos(theta2)
    w0 = cos_theta1*cos_theta2 + sin_theta1*sin_theta2
    w1 = R*cos_theta2
    w2 = L2 + w1
    w3 = 1/w2
    w4 = w0*w3
    w5 = L1_dot*w4
    w6 = -w5
    w7 = -cos_theta1*sin_theta2 + cos_theta2*sin_theta1
    w8 = w3*w7
    w9 = L1*w0
    w10 = w1 + w9
    w11 = R*sin_theta2
    w12 = w2**(-2)
    w13 = L1_dot*w12
    w14 = w13*w7
    w15 = L1*w7
    w16 = theta1_dot*w3
    w17 = w16*(-w11 + w15)
    w18 = theta1_dot*w12
    w19 = w10*w18
    w20 = R*sin_theta1
    w21 = L2*w7 + w20
    w22 = R*cos_theta1
    w23 = L2*w9
    w24 = L1*w20 - L2*w11 + L2*w15
    w25 = L2*w0 + w22
    w26 = w13*w25
    w27 = w18*w24
    # outputs
    out[0, 0] = 0
    out[0, 1] = 0
    out[0, 2] = 0
    out[0, 3] = 0
    out[0, 4] = 1
    out[0, 5] = 0
    out[1, 0] = 0
    out[1, 1] = 0
    out[1, 2] = 0
    out[1, 3] = 0
    out[1, 4] = 0
    out[1, 5] = 1
    out[2, 0] = -L1*theta1_dot*w8 - w6
    out[2, 1] = theta1_dot*w4
    out[2, 2] = w10*w3
    out[2, 3] = w8
    out[2, 4] = w11*w14 + w11*w19 + w17 + w6
    out[2, 5] = -w14 - w19
    out[3, 0] = -L1_dot*w21*w3 - w16*(L1*w22 + w23)
    out[3, 1] = -w16*w21
    out[3, 2] = -w24*w3
    out[3, 3] = w25*w3
    out[3, 4] = L1_dot*L2*w8 + w11*w26 - w11*w27 - w16*(-L2*w1 - w23)
    out[3, 5] = -w17 - w26 + w27 + w5


@njit(cache=True, error_model="numpy", _nrt=False)
def liftoff_reset_parameter_jacobian(x, p, out):
    """Jacobian of liftoff_reset with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.kernels.liftoff_reset, differentiated in the parameters (docs/equations.md).
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: shape (4, 7), column = layout SENS_*
    Total ops: 46
    """
    # inputs
    theta1 = x[0]
    L1 = x[1]
    theta1_dot = x[2]
    L1_dot = x[3]
    theta2 = x[4]
    L2 = x[5]
    R = p[3]
    # intermediate terms
    sin_theta1 = sin(theta1)
    sin_theta2 = sin(theta2)
    cos_theta1 = cos(theta1)
    cos_theta2 = cos(theta2)
    w0 = R*cos_theta2
    w1 = L2 + w0
    w2 = 1/w1
    w3 = -cos_theta1*sin_theta2 + cos_theta2*sin_theta1
    w4 = cos_theta2/w1**2
    w5 = L1_dot*w4
    w6 = cos_theta1*cos_theta2 + sin_theta1*sin_theta2
    w7 = theta1_dot*w4
    w8 = L1*sin_theta1
    w9 = L2*sin_theta2
    # outputs
    out[0, 0] = 0
    out[0, 1] = 0
    out[0, 2] = 0
    out[0, 3] = 0
    out[0, 4] = 0
    out[0, 5] = 0
    out[0, 6] = 0
    out[1, 0] = 0
    out[1, 1] = 0
    out[1, 2] = 0
    out[1, 3] = 0
    out[1, 4] = 0
    out[1, 5] = 0
    out[1, 6] = 0
    out[2, 0] = cos_theta2*theta1_dot*w2 - w3*w5 - w7*(L1*w6 + w0)
    out[2, 1] = 0
    out[2, 2] = 0
    out[2, 3] = 0
    out[2, 4] = 0
    out[2, 5] = 0
    out[2, 6] = 0
    out[3, 0] = L1_dot*cos_theta1*w2 - theta1_dot*w2*(w8 - w9) - w5*(L2*w6 + R*cos_theta1) + w7*(L1*L2*w3 + R*w8 - R*w9)
    out[3, 1] = 0
    out[3, 2] = 0
    out[3, 3] = 0
    out[3, 4] = 0
    out[3, 5] = 0
    out[3, 6] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def takeoff_reset(x, p, out):
    """Single-support state at take-off -> flight state (origin: the stance roller's c).

    Implements: A.2 at take-off (mass position and velocity through the stance limb).
    Derived by: derive.flight.takeoff_state (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: flight state, shape (4,)
    Total ops: 15
    """
    # inputs
    theta = x[0]
    L = x[1]
    theta_dot = x[2]
    L_dot = x[3]
    R = p[3]
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = L*sin_theta
    w1 = L*cos_theta
    # outputs
    out[0] = R*theta + w0
    out[1] = R + w1
    out[2] = L_dot*sin_theta + R*theta_dot + theta_dot*w1
    out[3] = L_dot*cos_theta - theta_dot*w0


@njit(cache=True, error_model="numpy", _nrt=False)
def takeoff_reset_jacobian(x, p, out):
    """Jacobian of takeoff_reset with respect to the state.

    Implements: A.2 at take-off (mass position and velocity through the stance limb), differentiated.
    Derived by: derive.flight.takeoff_state, differentiated (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: shape (4, 4)
    Total ops: 16
    """
    # inputs
    theta = x[0]
    L = x[1]
    theta_dot = x[2]
    L_dot = x[3]
    R = p[3]
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = L*cos_theta
    w1 = R + w0
    w2 = L*sin_theta
    w3 = -w2
    # outputs
    out[0, 0] = w1
    out[0, 1] = sin_theta
    out[0, 2] = 0
    out[0, 3] = 0
    out[1, 0] = w3
    out[1, 1] = cos_theta
    out[1, 2] = 0
    out[1, 3] = 0
    out[2, 0] = L_dot*cos_theta - theta_dot*w2
    out[2, 1] = cos_theta*theta_dot
    out[2, 2] = w1
    out[2, 3] = sin_theta
    out[3, 0] = -L_dot*sin_theta - theta_dot*w0
    out[3, 1] = -sin_theta*theta_dot
    out[3, 2] = w3
    out[3, 3] = cos_theta


@njit(cache=True, error_model="numpy", _nrt=False)
def takeoff_reset_parameter_jacobian(x, p, out):
    """Jacobian of takeoff_reset with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.flight.takeoff_state, differentiated in the parameters (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: shape (4, 7), column = layout SENS_*
    Total ops: 0
    """
    # inputs
    theta = x[0]
    theta_dot = x[2]
    # outputs
    out[0, 0] = theta
    out[0, 1] = 0
    out[0, 2] = 0
    out[0, 3] = 0
    out[0, 4] = 0
    out[0, 5] = 0
    out[0, 6] = 0
    out[1, 0] = 1
    out[1, 1] = 0
    out[1, 2] = 0
    out[1, 3] = 0
    out[1, 4] = 0
    out[1, 5] = 0
    out[1, 6] = 0
    out[2, 0] = theta_dot
    out[2, 1] = 0
    out[2, 2] = 0
    out[2, 3] = 0
    out[2, 4] = 0
    out[2, 5] = 0
    out[2, 6] = 0
    out[3, 0] = 0
    out[3, 1] = 0
    out[3, 2] = 0
    out[3, 3] = 0
    out[3, 4] = 0
    out[3, 5] = 0
    out[3, 6] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def landing_reset(x, p, t, out):
    """Flight state at touchdown (time t) -> single-support state of the limb that lands.

    Implements: A.2 inverted at theta = -(Theta - omega t), L = L0.
    Derived by: derive.flight.touchdown_state (docs/equations.md).
    x: 0: x (m), 1: y (m), 2: x_dot (m/s), 3: y_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: single-support state, shape (4,)
    Total ops: 17
    """
    # inputs
    x_dot = x[2]
    y_dot = x[3]
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    L0 = H - R  # spring slack length (m)
    Theta_td = Theta - omega*t  # swing-limb angle at time t (rad)
    # intermediate terms
    sin_Theta_td = sin(Theta_td)
    cos_Theta_td = cos(Theta_td)
    w0 = 1/(L0 + R*cos_Theta_td)
    # outputs
    out[0] = -Theta_td
    out[1] = L0
    out[2] = w0*(cos_Theta_td*x_dot + sin_Theta_td*y_dot)
    out[3] = w0*(-L0*sin_Theta_td*x_dot + y_dot*(L0*cos_Theta_td + R))


@njit(cache=True, error_model="numpy", _nrt=False)
def landing_reset_jacobian(x, p, t, out):
    """Jacobian of landing_reset with respect to the state.

    Implements: A.2 inverted at theta = -(Theta - omega t), L = L0, differentiated.
    Derived by: derive.flight.touchdown_state, differentiated (docs/equations.md).
    x: 0: x (m), 1: y (m), 2: x_dot (m/s), 3: y_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (4, 4)
    Total ops: 12
    """
    # inputs
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    L0 = H - R  # spring slack length (m)
    Theta_td = Theta - omega*t  # swing-limb angle at time t (rad)
    # intermediate terms
    sin_Theta_td = sin(Theta_td)
    cos_Theta_td = cos(Theta_td)
    w0 = 1/(L0 + R*cos_Theta_td)
    w1 = sin_Theta_td*w0
    # outputs
    out[0, 0] = 0
    out[0, 1] = 0
    out[0, 2] = 0
    out[0, 3] = 0
    out[1, 0] = 0
    out[1, 1] = 0
    out[1, 2] = 0
    out[1, 3] = 0
    out[2, 0] = 0
    out[2, 1] = 0
    out[2, 2] = cos_Theta_td*w0
    out[2, 3] = w1
    out[3, 0] = 0
    out[3, 1] = 0
    out[3, 2] = -L0*w1
    out[3, 3] = w0*(L0*cos_Theta_td + R)


@njit(cache=True, error_model="numpy", _nrt=False)
def landing_reset_parameter_jacobian(x, p, t, out):
    """Jacobian of landing_reset with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.flight.touchdown_state, differentiated in the parameters (docs/equations.md).
    x: 0: x (m), 1: y (m), 2: x_dot (m/s), 3: y_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (4, 7), column = layout SENS_*
    Total ops: 62
    """
    # inputs
    x_dot = x[2]
    y_dot = x[3]
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    # intermediate terms
    sin_Theta = sin(Theta)
    sin_omegat = sin(omega*t)
    cos_Theta = cos(Theta)
    cos_omegat = cos(omega*t)
    w0 = cos_Theta*cos_omegat + sin_Theta*sin_omegat
    w1 = w0*x_dot
    w2 = -cos_Theta*sin_omegat + cos_omegat*sin_Theta
    w3 = w2*y_dot
    w4 = w1 + w3
    w5 = 1 - w0
    w6 = H - R
    w7 = R*w0 + w6
    w8 = w7**(-2)
    w9 = w5*w8
    w10 = 1/w7
    w11 = w2*x_dot
    w12 = R*w2*w8
    w13 = w12*w4
    w14 = -w11*w6 + y_dot*(R + w0*w6)
    w15 = w1*w6
    w16 = w3*w6
    w17 = w12*w14
    # outputs
    out[0, 0] = 0
    out[0, 1] = 0
    out[0, 2] = -1
    out[0, 3] = t
    out[0, 4] = 0
    out[0, 5] = 0
    out[0, 6] = 0
    out[1, 0] = -1
    out[1, 1] = 0
    out[1, 2] = 0
    out[1, 3] = 0
    out[1, 4] = 0
    out[1, 5] = 0
    out[1, 6] = 0
    out[2, 0] = w4*w9
    out[2, 1] = 0
    out[2, 2] = w10*(w0*y_dot - w11) + w13
    out[2, 3] = -t*w13 + w10*(-t*w0*y_dot + t*w11)
    out[2, 4] = 0
    out[2, 5] = 0
    out[2, 6] = 0
    out[3, 0] = w10*(w11 + w5*y_dot) + w14*w9
    out[3, 1] = 0
    out[3, 2] = w10*(-w15 - w16) + w17
    out[3, 3] = -t*w17 + w10*(t*w15 + t*w16)
    out[3, 4] = 0
    out[3, 5] = 0
    out[3, 6] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def landing_reset_time_derivative(x, p, t, out):
    """Explicit time derivative of landing_reset.

    Implements: the saltation matrix's time term (retraction, derive/variants.py).
    Derived by: derive.flight.touchdown_state, differentiated in t (docs/equations.md).
    x: 0: x (m), 1: y (m), 2: x_dot (m/s), 3: y_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (4,)
    Total ops: 33
    """
    # inputs
    x_dot = x[2]
    y_dot = x[3]
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    L0 = H - R  # spring slack length (m)
    Theta_td = Theta - omega*t  # swing-limb angle at time t (rad)
    # intermediate terms
    sin_Theta_td = sin(Theta_td)
    cos_Theta_td = cos(Theta_td)
    w0 = L0 + R*cos_Theta_td
    w1 = 1/w0
    w2 = sin_Theta_td*x_dot
    w3 = cos_Theta_td*x_dot
    w4 = sin_Theta_td*y_dot
    w5 = R*sin_Theta_td/w0**2
    # outputs
    out[0] = omega
    out[1] = 0
    out[2] = -omega*(w1*(cos_Theta_td*y_dot - w2) + w5*(w3 + w4))
    out[3] = -omega*(w1*(-L0*w3 - L0*w4) + w5*(-L0*w2 + y_dot*(L0*cos_Theta_td + R)))


@njit(cache=True, error_model="numpy", _nrt=False)
def landing_step_length(x, p, t):
    """Step length c2 - c1 (m) fixed at a touchdown from flight (time t).

    Implements: A.2 at touchdown (docs/conventions.md geometry).
    Derived by: derive.flight.touchdown_step_length (docs/equations.md).
    x: 0: x (m), 1: y (m), 2: x_dot (m/s), 3: y_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    returns: c2 - c1 (m)
    Total ops: 5
    """
    # inputs
    x = x[0]
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    L0 = H - R  # spring slack length (m)
    Theta_td = Theta - omega*t  # swing-limb angle at time t (rad)
    # intermediate terms
    sin_Theta_td = sin(Theta_td)
    # outputs
    return L0*sin_Theta_td + R*Theta_td + x


@njit(cache=True, error_model="numpy", _nrt=False)
def landing_step_length_gradient(x, p, t, out):
    """Gradient of landing_step_length with respect to the state.

    Implements: A.2 at touchdown (docs/conventions.md geometry), differentiated.
    Derived by: derive.flight.touchdown_step_length, differentiated (docs/equations.md).
    x: 0: x (m), 1: y (m), 2: x_dot (m/s), 3: y_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (4,)
    Total ops: 0
    """
    # inputs
    # outputs
    out[0] = 1
    out[1] = 0
    out[2] = 0
    out[3] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def landing_step_length_parameter_gradient(x, p, t, out):
    """Jacobian of landing_step_length with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.flight.touchdown_step_length, differentiated in the parameters (docs/equations.md).
    x: 0: x (m), 1: y (m), 2: x_dot (m/s), 3: y_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (7,), column = layout SENS_*
    Total ops: 20
    """
    # inputs
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    # intermediate terms
    sin_Theta = sin(Theta)
    sin_omegat = sin(omega*t)
    cos_Theta = cos(Theta)
    cos_omegat = cos(omega*t)
    w0 = (H - R)*(cos_Theta*cos_omegat + sin_Theta*sin_omegat)
    # outputs
    out[0] = Theta + cos_Theta*sin_omegat - cos_omegat*sin_Theta - omega*t
    out[1] = 0
    out[2] = R + w0
    out[3] = -R*t - t*w0
    out[4] = 0
    out[5] = 0
    out[6] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def landing_step_length_time_derivative(x, p, t):
    """Explicit time derivative of landing_step_length.

    Implements: the saltation matrix's time term (retraction, derive/variants.py).
    Derived by: derive.flight.touchdown_step_length, differentiated in t (docs/equations.md).
    x: 0: x (m), 1: y (m), 2: x_dot (m/s), 3: y_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    returns: d(landing_step_length)/dt
    Total ops: 5
    """
    # inputs
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    L0 = H - R  # spring slack length (m)
    Theta_td = Theta - omega*t  # swing-limb angle at time t (rad)
    # intermediate terms
    cos_Theta_td = cos(Theta_td)
    # outputs
    return -omega*(L0*cos_Theta_td + R)


@njit(cache=True, error_model="numpy", _nrt=False)
def upright_start(u, out):
    """Upright single-support start of limb 1 from the shooter's unknowns.

    Implements: docs/conventions.md, half cycle step 1 (theta = 0, L_dot = 0).
    Derived by: derive.kernels.upright_start (docs/equations.md).
    u: 0: L (m), 1: theta_dot (rad/s)
    out: single-support state, shape (4,)
    Total ops: 0
    """
    # inputs
    L = u[0]
    theta_dot = u[1]
    # outputs
    out[0] = 0
    out[1] = L
    out[2] = theta_dot
    out[3] = 0
