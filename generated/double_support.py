# Generated from templates/kernels.py.jinja by `python -m derive generate`.
# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is stale.
# sympy 1.14.0, jinja2 3.1.6; symbolic inputs sha256 f3249df2aa6f34d5
"""Double support: trailing limb states plus the leading limb's configuration, closed loop by Eq. 2.

Each kernel reads flat float64 arrays (state ``x``, parameters ``p``; index constants in
``layout``) and either writes its result into ``out`` or returns a float.
"""

from math import cos, sin

from numba import njit


@njit(cache=True, error_model="numpy")
def ds_rhs(x, p, out):
    """Right-hand side dx/dt of double support.

    Implements: Eq. 1 (A.7-A.10) with the leading-limb rates of Eq. 2.
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad)
    out: dx/dt, shape (6,)
    Total ops: 117
    """
    # inputs
    theta1 = x[0]
    L1 = x[1]
    theta1_dot = x[2]
    L1_dot = x[3]
    theta2 = x[4]
    L2 = x[5]
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    sin_theta1 = sin(theta1)
    sin_theta2 = sin(theta2)
    sin_theta1_minus_theta2 = sin(theta1 - theta2)
    cos_theta1 = cos(theta1)
    cos_theta2 = cos(theta2)
    cos_theta1_minus_theta2 = cos(theta1 - theta2)
    w0 = K*L0
    w1 = theta1_dot**2
    w2 = L1*M
    w3 = L2*cos_theta1_minus_theta2
    w4 = R*cos_theta2
    w5 = 1/(L2 + w4)
    w6 = w0*w5
    w7 = R*cos_theta1
    w8 = L2**2
    w9 = K*w5*w8
    w10 = -K*L1 - K*L2*w5*w7 - M*cos_theta1*g - cos_theta1_minus_theta2*w9 + w0 + w1*w2 + w3*w6 + w6*w7
    w11 = R*sin_theta1
    w12 = 2*w2
    w13 = L1_dot*theta1_dot
    w14 = L1*L2*sin_theta1_minus_theta2
    w15 = L1*w11
    w16 = R*sin_theta2
    w17 = M*(K*L0*L2*R*sin_theta2*w5 + K*L1*L2*R*sin_theta1*w5 + K*L1*sin_theta1_minus_theta2*w5*w8 + L1*M*R*sin_theta1*w1 + L1*M*g*sin_theta1 - 2*M*w13*w7 - w12*w13 - w14*w6 - w15*w6 - w16*w9)
    w18 = 1/(M**2*(L1 + w7)**2)
    w19 = L1_dot*w5
    w20 = theta1_dot*w5
    # outputs
    out[0] = theta1_dot
    out[1] = L1_dot
    out[2] = -w18*(M*w10*w11 - w17)
    out[3] = -w18*(w10*(-L1**2*M - M*R**2 - w12*w7) + w11*w17)
    out[4] = sin_theta1_minus_theta2*w19 + w20*(L1*cos_theta1_minus_theta2 + w4)
    out[5] = w19*(w3 + w7) - w20*(-L2*w16 + w14 + w15)


@njit(cache=True, error_model="numpy")
def ds_jacobian(x, p, out):
    """State Jacobian d(dx/dt)/dx of double support.

    Implements: derivative of Eq. 1 and Eq. 2.
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad)
    out: shape (6, 6), row = rate
    Total ops: 391
    """
    # inputs
    theta1 = x[0]
    L1 = x[1]
    theta1_dot = x[2]
    L1_dot = x[3]
    theta2 = x[4]
    L2 = x[5]
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    sin_theta1 = sin(theta1)
    sin_theta2 = sin(theta2)
    sin_theta1_minus_theta2 = sin(theta1 - theta2)
    cos_theta1 = cos(theta1)
    cos_theta2 = cos(theta2)
    cos_theta1_minus_theta2 = cos(theta1 - theta2)
    w0 = R*sin_theta1
    w1 = K*L0
    w2 = K*L1
    w3 = M*g
    w4 = cos_theta1*w3
    w5 = theta1_dot**2
    w6 = M*w5
    w7 = L1*w6
    w8 = L2*cos_theta1_minus_theta2
    w9 = R*cos_theta2
    w10 = L2 + w9
    w11 = 1/w10
    w12 = w1*w11
    w13 = R*cos_theta1
    w14 = w11*w13
    w15 = K*w14
    w16 = cos_theta1_minus_theta2*w11
    w17 = L2**2
    w18 = K*w17
    w19 = -L2*w15 + w1*w14 + w1 + w12*w8 - w16*w18 - w2 - w4 + w7
    w20 = M*w19
    w21 = 2*M
    w22 = L1*w21
    w23 = L1_dot*theta1_dot
    w24 = w21*w23
    w25 = sin_theta1_minus_theta2*w11
    w26 = L1*w25
    w27 = w1*w26
    w28 = L1*w0
    w29 = R*sin_theta2
    w30 = w11*w18
    w31 = M*(K*L0*L2*R*sin_theta2*w11 + K*L1*L2*R*sin_theta1*w11 + K*L1*sin_theta1_minus_theta2*w11*w17 + L1*M*R*sin_theta1*w5 + L1*M*g*sin_theta1 - L2*w27 - w12*w28 - w13*w24 - w22*w23 - w29*w30)
    w32 = w0*w20 - w31
    w33 = M**2
    w34 = 1/w33
    w35 = L1 + w13
    w36 = w35**(-3)
    w37 = 2*w34*w36
    w38 = w0*w11
    w39 = K*L2
    w40 = w18*w25
    w41 = L2*w25
    w42 = w1*w41
    w43 = sin_theta1*w3 - w0*w12 + w38*w39 + w40 - w42
    w44 = M*w0
    w45 = L2*w2
    w46 = L1*w13
    w47 = w17*w2
    w48 = L1*cos_theta1_minus_theta2
    w49 = L2*w48
    w50 = -w12*w49 + w16*w47
    w51 = M*(L1*w4 + w0*w24 - w12*w46 + w13*w7 + w14*w45 + w50)
    w52 = w35**(-2)
    w53 = w34*w52
    w54 = -K + M*w5
    w55 = M*(w0*w6 - w24 + w43)
    w56 = w13*w21
    w57 = M*(2*L1*M*R*sin_theta1*theta1_dot - L1_dot*w22 - L1_dot*w56)
    w58 = theta1_dot*w22
    w59 = w52*(-theta1_dot*w56 - w58)/M
    w60 = w10**(-2)
    w61 = w1*w60
    w62 = w61*w8
    w63 = R**2
    w64 = sin_theta2*w63
    w65 = cos_theta1*w64
    w66 = w18*w60
    w67 = -cos_theta1_minus_theta2*w29*w66 + w29*w62 - w39*w60*w65 - w40 + w42 + w61*w65
    w68 = sin_theta2**2
    w69 = L1*sin_theta1_minus_theta2
    w70 = L2*w69
    w71 = w61*w70
    w72 = M*(K*L0*L2*R*cos_theta2*w11 + K*L0*L2*w60*w63*w68 + K*L1*L2*sin_theta1*sin_theta2*w60*w63 + K*L1*R*sin_theta1_minus_theta2*sin_theta2*w17*w60 - L1*sin_theta1*w61*w64 - w29*w71 - w30*w9 - w50 - w63*w66*w68)
    w73 = 2*K*w11
    w74 = K*L0*cos_theta1_minus_theta2*w11 + K*L2*R*cos_theta1*w60 + K*cos_theta1_minus_theta2*w17*w60 - w1*w13*w60 - w15 - w62 - w73*w8
    w75 = L2*w29
    w76 = M*(-sin_theta1_minus_theta2*w47*w60 - w0*w45*w60 + w12*w29 + w2*w38 + 2*w2*w41 - w27 + w28*w61 + w29*w66 - w61*w75 + w71 - w73*w75)
    w77 = -L1**2*M - M*w63 - w13*w22
    w78 = w0*w31 + w19*w77
    w79 = L1_dot*w16
    w80 = -w79
    w81 = w48 + w9
    w82 = L1_dot*w60
    w83 = sin_theta1_minus_theta2*w82
    w84 = theta1_dot*w11
    w85 = w84*(-w29 + w69)
    w86 = theta1_dot*w60
    w87 = w81*w86
    w88 = L2*sin_theta1_minus_theta2 + w0
    w89 = w28 + w70 - w75
    w90 = w13 + w8
    w91 = w82*w90
    w92 = w86*w89
    # outputs
    out[0, 0] = 0
    out[0, 1] = 0
    out[0, 2] = 1
    out[0, 3] = 0
    out[0, 4] = 0
    out[0, 5] = 0
    out[1, 0] = 0
    out[1, 1] = 0
    out[1, 2] = 0
    out[1, 3] = 1
    out[1, 4] = 0
    out[1, 5] = 0
    out[2, 0] = -w0*w32*w37 - w53*(w13*w20 + w43*w44 - w51)
    out[2, 1] = 2*w32*w34*w36 - w53*(w44*w54 - w55)
    out[2, 2] = -w53*(2*theta1_dot*w28*w33 - w57)
    out[2, 3] = w59
    out[2, 4] = -w53*(w44*w67 - w72)
    out[2, 5] = -w53*(w44*w74 - w76)
    out[3, 0] = -w0*w37*w78 - w53*(w0*w19*w22 + w0*w51 + w13*w31 + w43*w77)
    out[3, 1] = 2*w34*w36*w78 - w53*(w0*w55 + w19*(-w22 - w56) + w54*w77)
    out[3, 2] = -w53*(w0*w57 + w58*w77)
    out[3, 3] = -w0*w59
    out[3, 4] = -w53*(w0*w72 + w67*w77)
    out[3, 5] = -w53*(w0*w76 + w74*w77)
    out[4, 0] = -theta1_dot*w26 - w80
    out[4, 1] = theta1_dot*w16
    out[4, 2] = w11*w81
    out[4, 3] = w25
    out[4, 4] = w29*w83 + w29*w87 + w80 + w85
    out[4, 5] = -w83 - w87
    out[5, 0] = -L1_dot*w11*w88 - w84*(w46 + w49)
    out[5, 1] = -w84*w88
    out[5, 2] = -w11*w89
    out[5, 3] = w11*w90
    out[5, 4] = L1_dot*w41 + w29*w91 - w29*w92 - w84*(-L2*w9 - w49)
    out[5, 5] = w79 - w85 - w91 + w92


@njit(cache=True, error_model="numpy")
def ds_energy(x, p):
    """Total energy TE in J (kinetic + both springs + gravity).

    Implements: Eq. 4.
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad)
    returns: TE (J)
    Total ops: 35
    """
    # inputs
    theta1 = x[0]
    L1 = x[1]
    theta1_dot = x[2]
    L1_dot = x[3]
    L2 = x[5]
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    sin_theta1 = sin(theta1)
    cos_theta1 = cos(theta1)
    w0 = (1/2)*M
    w1 = M*R
    w2 = L1*cos_theta1
    w3 = theta1_dot**2
    w4 = w0*w3
    w5 = (1/2)*K
    # outputs
    return L1**2*w4 + L1_dot**2*w0 + L1_dot*sin_theta1*theta1_dot*w1 + M*g*(R + w2) + R**2*w4 + w1*w2*w3 + w5*(L0 - L1)**2 + w5*(L0 - L2)**2


@njit(cache=True, error_model="numpy")
def ds_events(x, p, out):
    """Guard values of double support.

    Implements: CONVENTIONS.md events.
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad)
    out: shape (4,): liftoff (+1), leading_unload (+1), falling_backward (-1), bottom_out (-1)
    Total ops: 4
    """
    # inputs
    theta1 = x[0]
    L1 = x[1]
    theta1_dot = x[2]
    L2 = x[5]
    H = p[2]
    R = p[3]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    cos_theta1 = cos(theta1)
    # outputs
    out[0] = -L0 + L1
    out[1] = -L0 + L2
    out[2] = theta1_dot
    out[3] = L1*cos_theta1


@njit(cache=True, error_model="numpy")
def ds_event_gradients(x, p, out):
    """Gradients of the double-support guards.

    Implements: CONVENTIONS.md events.
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad)
    out: shape (4, 6)
    Total ops: 4
    """
    # inputs
    theta1 = x[0]
    L1 = x[1]
    # intermediate terms
    sin_theta1 = sin(theta1)
    cos_theta1 = cos(theta1)
    # outputs
    out[0, 0] = 0
    out[0, 1] = 1
    out[0, 2] = 0
    out[0, 3] = 0
    out[0, 4] = 0
    out[0, 5] = 0
    out[1, 0] = 0
    out[1, 1] = 0
    out[1, 2] = 0
    out[1, 3] = 0
    out[1, 4] = 0
    out[1, 5] = 1
    out[2, 0] = 0
    out[2, 1] = 0
    out[2, 2] = 1
    out[2, 3] = 0
    out[2, 4] = 0
    out[2, 5] = 0
    out[3, 0] = -L1*sin_theta1
    out[3, 1] = cos_theta1
    out[3, 2] = 0
    out[3, 3] = 0
    out[3, 4] = 0
    out[3, 5] = 0
