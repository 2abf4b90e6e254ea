# Generated from templates/kernels.py.jinja by `python -m derive generate`.
# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is stale.
# sympy 1.14.0, jinja2 3.1.6; symbolic inputs sha256 6bb75058a9b4ddb6
"""Single support: one stance limb, the swing spring slack (L2 = L0).

Each kernel reads flat float64 arrays (state ``x``, parameters ``p``, unknowns ``u``; index
constants in ``layout``; symbols and signs in docs/conventions.md) and either writes its
result into ``out`` or returns a float.  Kernels allocate
nothing, so they are compiled without numba's reference counting (``_nrt=False``).
"""

from math import cos, sin

from numba import njit


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_rhs(x, p, out):
    """Right-hand side dx/dt of single support.

    Implements: Eq. 1 with L2 = L0 (A.9, A.10), solved for (theta'', L'').
    Derived by: derive.lagrange.single_support_accelerations (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: dx/dt, shape (4,)
    Total ops: 55
    """
    # inputs
    theta = x[0]
    L = x[1]
    theta_dot = x[2]
    L_dot = x[3]
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = K*L
    w1 = R*sin_theta
    w2 = L*M
    w3 = g*sin_theta
    w4 = L_dot*theta_dot
    w5 = 2*w4
    w6 = R*cos_theta
    w7 = M*g
    w8 = w5*w6
    w9 = 1/(M*(L + w6)**2)
    w10 = 2*L
    w11 = theta_dot**2
    # outputs
    out[0] = theta_dot
    out[1] = L_dot
    out[2] = w9*(-K*L0*w1 - M*w8 + sin_theta*w6*w7 + w0*w1 + w2*w3 - w2*w5)
    out[3] = w9*(M*w1*(-L*w1*w11 - L*w3 + w10*w4 + w8) + (L**2 + R**2 + w10*w6)*(K*L0 + L*M*w11 - cos_theta*w7 - w0))


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_rhs_jacobian(x, p, rates, out):
    """ss_rhs and its state Jacobian d(dx/dt)/dx, in one pass.

    Implements: Eq. 1 with L2 = L0 (A.9, A.10), solved for (theta'', L''), differentiated.
    Derived by: derive.lagrange.single_support_accelerations, differentiated (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    rates: dx/dt, shape (4,), as ss_rhs to the last bit; out: shape (4, 4), row = rate
    Total ops: 194
    """
    # inputs
    theta = x[0]
    L = x[1]
    theta_dot = x[2]
    L_dot = x[3]
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = K*L
    w1 = R*sin_theta
    w2 = L*M
    w3 = g*sin_theta
    w4 = L_dot*theta_dot
    w5 = 2*w4
    w6 = R*cos_theta
    w7 = M*g
    w8 = w5*w6
    w9 = 1/(M*(L + w6)**2)
    w10 = 2*L
    w11 = theta_dot**2
    v0 = R*cos_theta
    v1 = K*L
    v2 = cos_theta*g
    v3 = L*v2
    v4 = K*L0
    v5 = R*sin_theta
    v6 = L_dot*theta_dot
    v7 = 2*v6
    v8 = M*v7
    v9 = 1/M
    v10 = L + v0
    v11 = v10**(-2)
    v12 = v11*v9
    v13 = g*sin_theta
    v14 = M*v13
    v15 = 2*L
    v16 = v15*v6
    v17 = 2*v0
    v18 = v17*v6
    v19 = 2*v9/v10**3
    v20 = v19*(L*v14 - M*v16 - M*v18 + v0*v14 + v1*v5 - v4*v5)
    v21 = L_dot*v15
    v22 = L_dot*v17
    v23 = theta_dot*v15
    v24 = M*v23
    v25 = theta_dot*v17
    v26 = theta_dot**2
    v27 = v26*v5
    v28 = M*(-L*v13 - L*v27 + v16 + v18)
    v29 = L**2 + R**2 + v0*v15
    v30 = K*L0 + L*M*v26 - M*v2 - v1
    v31 = v19*(v28*v5 + v29*v30)
    v32 = M*v5
    # outputs
    rates[0] = theta_dot
    rates[1] = L_dot
    rates[2] = w9*(-K*L0*w1 - M*w8 + sin_theta*w6*w7 + w0*w1 + w2*w3 - w2*w5)
    rates[3] = w9*(M*w1*(-L*w1*w11 - L*w3 + w10*w4 + w8) + (L**2 + R**2 + w10*w6)*(K*L0 + L*M*w11 - cos_theta*w7 - w0))
    out[0, 0] = 0
    out[0, 1] = 0
    out[0, 2] = 1
    out[0, 3] = 0
    out[1, 0] = 0
    out[1, 1] = 0
    out[1, 2] = 0
    out[1, 3] = 1
    out[2, 0] = v12*(M*R*g*(2*cos_theta**2 - 1) + M*v3 + v0*v1 - v0*v4 + v5*v8) + v20*v5
    out[2, 1] = v12*(K*v5 + v14 - v8) - v20
    out[2, 2] = v12*(-M*v21 - M*v22)
    out[2, 3] = v12*(-M*v25 - v24)
    out[3, 0] = v12*(v0*v28 + v14*v29 - v15*v30*v5 + v32*(-L*v0*v26 - v3 - v5*v7)) + v31*v5
    out[3, 1] = v12*(v29*(-K + M*v26) + v30*(v15 + v17) + v32*(2*L_dot*theta_dot - v13 - v27)) - v31
    out[3, 2] = v12*(v24*v29 + v32*(v21 + v22 - v23*v5))
    out[3, 3] = v11*v5*(v23 + v25)


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_parameter_jacobian(x, p, out):
    """Jacobian of ss_rhs with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.lagrange.single_support_accelerations, differentiated in the parameters (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: shape (4, 7), column = layout SENS_*
    Total ops: 100
    """
    # inputs
    theta = x[0]
    L = x[1]
    theta_dot = x[2]
    L_dot = x[3]
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = 1/M
    w1 = R*cos_theta
    w2 = L + w1
    w3 = w2**(-2)
    w4 = K*L
    w5 = R*sin_theta
    w6 = M*g
    w7 = cos_theta*w6
    w8 = L_dot*theta_dot
    w9 = 2*cos_theta
    w10 = H - R
    w11 = K*w10
    w12 = L*sin_theta
    w13 = 2*L
    w14 = w13*w8
    w15 = 2*w1*w8
    w16 = w0*w9/w2**3
    w17 = L*w5
    w18 = w0*w3
    w19 = theta_dot**2
    w20 = M*(-g*w12 + w14 + w15 - w17*w19)
    w21 = L**2 + R**2 + w1*w13
    w22 = K*w10 + L*M*w19 - w4 - w7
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
    out[2, 0] = w0*w3*(K*w5 - M*w8*w9 - sin_theta*w11 + sin_theta*w4 + sin_theta*w7) - w16*(-M*w14 - M*w15 + sin_theta*w1*w6 - w11*w5 + w12*w6 + w4*w5)
    out[2, 1] = w18*(-w10*w5 + w17)
    out[2, 2] = 0
    out[2, 3] = 0
    out[2, 4] = 0
    out[2, 5] = 0
    out[2, 6] = 0
    out[3, 0] = w0*w3*(-K*w21 + M*w5*(-L*sin_theta*w19 + 2*L_dot*cos_theta*theta_dot) + sin_theta*w20 + w22*(2*R + cos_theta*w13)) - w16*(w20*w5 + w21*w22)
    out[3, 1] = w18*w21*(H - L - R)
    out[3, 2] = 0
    out[3, 3] = 0
    out[3, 4] = 0
    out[3, 5] = 0
    out[3, 6] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_energy(x, p):
    """Total energy TE in J (kinetic + springs + gravity).

    Implements: Eq. 4.
    Derived by: derive.kinematics.total_energy (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    returns: TE (J)
    Total ops: 31
    """
    # inputs
    theta = x[0]
    L = x[1]
    theta_dot = x[2]
    L_dot = x[3]
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = (1/2)*M
    w1 = M*R
    w2 = L*cos_theta
    w3 = theta_dot**2
    w4 = w0*w3
    # outputs
    return (1/2)*K*(-L + L0)**2 + L**2*w4 + L_dot**2*w0 + L_dot*sin_theta*theta_dot*w1 + M*g*(R + w2) + R**2*w4 + w1*w2*w3


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_energy_parts(x, p, out):
    """Energy partition of single support in J.

    Implements: Eq. 4, term by term (A.1, A.3).
    Derived by: derive.kernels.single_support_energy_parts (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: shape (3,): kinetic (J), spring (J), gravitational (J)
    Total ops: 29
    """
    # inputs
    theta = x[0]
    L = x[1]
    theta_dot = x[2]
    L_dot = x[3]
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = (1/2)*M
    w1 = M*R
    w2 = theta_dot**2
    w3 = L*cos_theta
    w4 = w0*w2
    # outputs
    out[0] = L**2*w4 + L_dot**2*w0 + L_dot*sin_theta*theta_dot*w1 + R**2*w4 + w1*w2*w3
    out[1] = (1/2)*K*(-L + L0)**2
    out[2] = M*g*(R + w3)


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_events(x, p, t, out):
    """Guard values of single support at time t.

    Implements: docs/conventions.md events; touchdown at the swing angle (derive/variants.py).
    Derived by: derive.kernels.single_support_events (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (5,): touchdown (-1), takeoff (+1), upright (+1), falling_backward (-1), bottom_out (-1)
    Total ops: 6
    """
    # inputs
    theta = x[0]
    L = x[1]
    theta_dot = x[2]
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    L0 = H - R  # spring slack length (m)
    Theta_td = Theta - omega*t  # swing-limb angle at time t (rad)
    # intermediate terms
    cos_Theta_td = cos(Theta_td)
    cos_theta = cos(theta)
    w0 = L*cos_theta
    # outputs
    out[0] = -L0*cos_Theta_td + w0
    out[1] = L - L0
    out[2] = theta
    out[3] = theta_dot
    out[4] = w0


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_event_gradients(x, p, t, out):
    """Jacobian of ss_events with respect to the state.

    Implements: docs/conventions.md events; touchdown at the swing angle (derive/variants.py), differentiated.
    Derived by: derive.kernels.single_support_events, differentiated (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (5, 4)
    Total ops: 4
    """
    # inputs
    theta = x[0]
    L = x[1]
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = -L*sin_theta
    # outputs
    out[0, 0] = w0
    out[0, 1] = cos_theta
    out[0, 2] = 0
    out[0, 3] = 0
    out[1, 0] = 0
    out[1, 1] = 1
    out[1, 2] = 0
    out[1, 3] = 0
    out[2, 0] = 1
    out[2, 1] = 0
    out[2, 2] = 0
    out[2, 3] = 0
    out[3, 0] = 0
    out[3, 1] = 0
    out[3, 2] = 1
    out[3, 3] = 0
    out[4, 0] = w0
    out[4, 1] = cos_theta
    out[4, 2] = 0
    out[4, 3] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_event_parameter_gradients(x, p, t, out):
    """Jacobian of ss_events with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.kernels.single_support_events, differentiated in the parameters (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (5, 7), column = layout SENS_*
    Total ops: 14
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
    w0 = (H - R)*(-cos_Theta*sin_omegat + cos_omegat*sin_Theta)
    # outputs
    out[0, 0] = cos_Theta*cos_omegat + sin_Theta*sin_omegat
    out[0, 1] = 0
    out[0, 2] = w0
    out[0, 3] = -t*w0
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
    out[4, 2] = 0
    out[4, 3] = 0
    out[4, 4] = 0
    out[4, 5] = 0
    out[4, 6] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_event_time_derivatives(x, p, t, out):
    """Explicit time derivative of ss_events.

    Implements: the saltation matrix's time term (retraction, derive/variants.py).
    Derived by: derive.kernels.single_support_events, differentiated in t (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    t: time from the upright start of the half cycle (s)
    out: shape (5,)
    Total ops: 4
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
    # outputs
    out[0] = -L0*omega*sin_Theta_td
    out[1] = 0
    out[2] = 0
    out[3] = 0
    out[4] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_start_margins(x, p, out):
    """Margins of a valid upright start (all must be > 0).

    Implements: docs/conventions.md, half cycle step 1.
    Derived by: derive.kernels.start_margins (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: shape (3,): compressed (m), below_slack (m), swing_clearance (m)
    Total ops: 6
    """
    # inputs
    theta = x[0]
    L = x[1]
    H = p[2]
    R = p[3]
    Theta = p[5]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    cos_Theta = cos(Theta)
    cos_theta = cos(theta)
    # outputs
    out[0] = L
    out[1] = -L + L0
    out[2] = L*cos_theta - L0*cos_Theta


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_start_min_length(p):
    """Shortest spring length of a valid upright start, the swing roller on the ground.

    Implements: docs/conventions.md, half cycle step 1 (swing_clearance = 0 at theta = 0).
    Derived by: derive.kernels.start_min_length (docs/equations.md).
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    returns: L0 cos(Theta) (m)
    Total ops: 2
    """
    # inputs
    H = p[2]
    R = p[3]
    Theta = p[5]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    cos_Theta = cos(Theta)
    # outputs
    return L0*cos_Theta


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_actuation_rhs(x, p, out):
    """What the damper, hip torque and push-off add to dx/dt of single support.

    Implements: Eq. 1 with generalized forces Q1 + J^T Q2 (derive/actuation.py).
    Derived by: derive.actuation.single_support_accelerations (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: dx/dt, shape (4,), added to
    Total ops: 25
    """
    # inputs
    theta = x[0]
    L = x[1]
    L_dot = x[3]
    M = p[0]
    H = p[2]
    R = p[3]
    damping = p[7]
    hip_torque = p[8]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = R*sin_theta
    w1 = L_dot*damping*(-L + L0)
    w2 = R*cos_theta
    w3 = 1/(M*(L + w2)**2)
    # outputs
    out[2] += w3*(hip_torque + w0*w1)
    out[3] += w3*(-hip_torque*w0 - w1*(L**2 + 2*L*w2 + R**2))


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_actuation_rhs_jacobian(x, p, rates, out):
    """ss_actuation_rhs and its state Jacobian d(dx/dt)/dx, in one pass (added to both).

    Implements: Eq. 1 with generalized forces Q1 + J^T Q2 (derive/actuation.py), differentiated.
    Derived by: derive.actuation.single_support_accelerations, differentiated (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    rates: shape (4,), added to; out: shape (4, 4), row = rate, added to
    Total ops: 81
    """
    # inputs
    theta = x[0]
    L = x[1]
    L_dot = x[3]
    M = p[0]
    H = p[2]
    R = p[3]
    damping = p[7]
    hip_torque = p[8]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = R*sin_theta
    w1 = L_dot*damping*(-L + L0)
    w2 = R*cos_theta
    w3 = 1/(M*(L + w2)**2)
    v0 = R*cos_theta
    v1 = 1/M
    v2 = L + v0
    v3 = v1/v2**2
    v4 = -L + L0
    v5 = L_dot*damping
    v6 = v4*v5
    v7 = R*sin_theta
    v8 = v6*v7
    v9 = 2*v1/v2**3
    v10 = v9*(hip_torque + v8)
    v11 = damping*v3*v4
    v12 = 2*L
    v13 = L**2 + R**2 + v0*v12
    v14 = v9*(-hip_torque*v7 - v13*v4*v5)
    # outputs
    rates[2] += w3*(hip_torque + w0*w1)
    rates[3] += w3*(-hip_torque*w0 - w1*(L**2 + 2*L*w2 + R**2))
    out[2, 0] += v0*v3*v6 + v10*v7
    out[2, 1] += -v10 - v3*v5*v7
    out[2, 3] += v11*v7
    out[3, 0] += v14*v7 + v3*(-hip_torque*v0 + v12*v8)
    out[3, 1] += -v14 + v3*(L_dot*damping*v13 - v6*(2*v0 + v12))
    out[3, 3] += -v11*v13


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_actuation_parameter_jacobian(x, p, out):
    """Jacobian of ss_actuation_rhs with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.actuation.single_support_accelerations, differentiated in the parameters (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: shape (4, 7), column = layout SENS_*, added to
    Total ops: 61
    """
    # inputs
    theta = x[0]
    L = x[1]
    L_dot = x[3]
    M = p[0]
    H = p[2]
    R = p[3]
    damping = p[7]
    hip_torque = p[8]
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = H - L - R
    w1 = L_dot*damping
    w2 = sin_theta*w1
    w3 = 1/M
    w4 = R*cos_theta
    w5 = L + w4
    w6 = 2*cos_theta*w3/w5**3
    w7 = w5**(-2)
    w8 = w3*w7
    w9 = R*sin_theta*w8
    w10 = L_dot*w0
    w11 = hip_torque*sin_theta
    w12 = 2*L
    w13 = L**2 + R**2 + w12*w4
    # outputs
    out[2, 0] += w3*w7*(L_dot*damping*sin_theta*w0 - R*w2) - w6*(R*w0*w2 + hip_torque)
    out[2, 4] += w10*w9
    out[2, 5] += w8
    out[3, 0] += w3*w7*(L_dot*damping*w13 - w0*w1*(2*R + cos_theta*w12) - w11) - w6*(-R*w11 - w0*w1*w13)
    out[3, 4] += -w10*w13*w8
    out[3, 5] += -w9


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_power(x, p):
    """Power of the dampers and actuators in single support, dE/dt in W.

    Implements: dE/dt = sum of -b (L0_i - L_i) L_i'^2 + tau theta_i' (derive/actuation.py).
    Derived by: derive.actuation.single_support_power (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    returns: dE/dt (W)
    Total ops: 6
    """
    # inputs
    L = x[1]
    theta_dot = x[2]
    L_dot = x[3]
    H = p[2]
    R = p[3]
    damping = p[7]
    hip_torque = p[8]
    L0 = H - R  # spring slack length (m)
    # outputs
    return -L_dot**2*damping*(-L + L0) + hip_torque*theta_dot
