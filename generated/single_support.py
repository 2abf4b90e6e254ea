# Generated from templates/kernels.py.jinja by `python -m derive generate`.
# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is stale.
# sympy 1.14.0, jinja2 3.1.6; symbolic inputs sha256 006a42706b0457d7
"""Single support: one stance limb, the swing spring slack (L2 = L0).

Each kernel reads flat float64 arrays (state ``x``, parameters ``p``; index constants in
``layout``) and either writes its result into ``out`` or returns a float.
"""

from math import cos, sin

from numba import njit


@njit(cache=True, error_model="numpy")
def ss_rhs(x, p, out):
    """Right-hand side dx/dt of single support.

    Implements: Eq. 1 with L2 = L0 (A.9, A.10), solved for (theta'', L'').
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad)
    out: dx/dt, shape (4,)
    Total ops: 57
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
    sin_2theta = sin(2*theta)
    cos_theta = cos(theta)
    w0 = K*L
    w1 = R*sin_theta
    w2 = L*M
    w3 = g*sin_theta
    w4 = L_dot*theta_dot
    w5 = 2*w4
    w6 = M*g
    w7 = R*cos_theta
    w8 = w5*w7
    w9 = 1/(M*(L + w7)**2)
    w10 = 2*L
    w11 = theta_dot**2
    # outputs
    out[0] = theta_dot
    out[1] = L_dot
    out[2] = w9*(-K*L0*w1 - M*w8 + (1/2)*R*sin_2theta*w6 + w0*w1 + w2*w3 - w2*w5)
    out[3] = w9*(M*w1*(-L*w1*w11 - L*w3 + w10*w4 + w8) + (L**2 + R**2 + w10*w7)*(K*L0 + L*M*w11 - cos_theta*w6 - w0))


@njit(cache=True, error_model="numpy")
def ss_jacobian(x, p, out):
    """State Jacobian d(dx/dt)/dx of single support.

    Implements: derivative of Eq. 1 (variational equations).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad)
    out: shape (4, 4), row = rate
    Total ops: 139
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
    sin_2theta = sin(2*theta)
    cos_theta = cos(theta)
    cos_2theta = cos(2*theta)
    w0 = R*cos_theta
    w1 = K*L
    w2 = cos_theta*g
    w3 = L*w2
    w4 = M*R*g
    w5 = K*L0
    w6 = R*sin_theta
    w7 = L_dot*theta_dot
    w8 = 2*w7
    w9 = M*w8
    w10 = 1/M
    w11 = L + w0
    w12 = w11**(-2)
    w13 = w10*w12
    w14 = g*sin_theta
    w15 = M*w14
    w16 = 2*L
    w17 = w16*w7
    w18 = 2*w0
    w19 = w18*w7
    w20 = 2*w10/w11**3
    w21 = w20*(L*w15 - M*w17 - M*w19 + (1/2)*sin_2theta*w4 + w1*w6 - w5*w6)
    w22 = L_dot*w16
    w23 = L_dot*w18
    w24 = theta_dot*w16
    w25 = M*w24
    w26 = theta_dot*w18
    w27 = theta_dot**2
    w28 = w27*w6
    w29 = M*(-L*w14 - L*w28 + w17 + w19)
    w30 = L**2 + R**2 + w0*w16
    w31 = K*L0 + L*M*w27 - M*w2 - w1
    w32 = w20*(w29*w6 + w30*w31)
    w33 = M*w6
    # outputs
    out[0, 0] = 0
    out[0, 1] = 0
    out[0, 2] = 1
    out[0, 3] = 0
    out[1, 0] = 0
    out[1, 1] = 0
    out[1, 2] = 0
    out[1, 3] = 1
    out[2, 0] = w13*(M*w3 + cos_2theta*w4 + w0*w1 - w0*w5 + w6*w9) + w21*w6
    out[2, 1] = w13*(K*w6 + w15 - w9) - w21
    out[2, 2] = w13*(-M*w22 - M*w23)
    out[2, 3] = w13*(-M*w26 - w25)
    out[3, 0] = w13*(w0*w29 + w15*w30 - w16*w31*w6 + w33*(-L*w0*w27 - w3 - w6*w8)) + w32*w6
    out[3, 1] = w13*(w30*(-K + M*w27) + w31*(w16 + w18) + w33*(2*L_dot*theta_dot - w14 - w28)) - w32
    out[3, 2] = w13*(w25*w30 + w33*(w22 + w23 - w24*w6))
    out[3, 3] = w12*w6*(w24 + w26)


@njit(cache=True, error_model="numpy")
def ss_energy(x, p):
    """Total energy TE in J (kinetic + springs + gravity).

    Implements: Eq. 4.
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad)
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


@njit(cache=True, error_model="numpy")
def ss_events(x, p, out):
    """Guard values of single support.

    Implements: CONVENTIONS.md events.
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad)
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
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    cos_Theta = cos(Theta)
    cos_theta = cos(theta)
    w0 = L*cos_theta
    # outputs
    out[0] = -L0*cos_Theta + w0
    out[1] = L - L0
    out[2] = theta
    out[3] = theta_dot
    out[4] = w0


@njit(cache=True, error_model="numpy")
def ss_event_gradients(x, p, out):
    """Gradients of the single-support guards.

    Implements: CONVENTIONS.md events.
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad)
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
