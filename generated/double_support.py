# Generated from templates/kernels.py.jinja by `python -m derive generate`.
# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is stale.
# sympy 1.14.0, jinja2 3.1.6; symbolic inputs sha256 d98d5c10f6366d1b
"""Double support: trailing limb states plus the leading limb's configuration, closed loop by Eq. 2.

Each kernel reads flat float64 arrays (state ``x``, parameters ``p``, unknowns ``u``; index
constants in ``layout``; symbols and signs in docs/conventions.md) and either writes its
result into ``out`` or returns a float.  Kernels allocate
nothing, so they are compiled without numba's reference counting (``_nrt=False``).
"""

from math import cos, sin

from numba import njit


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_rhs(x, p, out):
    """Right-hand side dx/dt of double support.

    Implements: Eq. 1 (A.7-A.10) with the leading-limb rates of Eq. 2.
    Derived by: derive.lagrange.double_support_accelerations, derive.constraint.leading_rates (docs/equations.md).
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s)
    out: dx/dt, shape (6,)
    Total ops: 121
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
    cos_theta1 = cos(theta1)
    cos_theta2 = cos(theta2)
    w0 = K*L0
    w1 = theta1_dot**2
    w2 = L1*M
    w3 = R*cos_theta1
    w4 = R*cos_theta2
    w5 = 1/(L2 + w4)
    w6 = w0*w5
    w7 = cos_theta1*cos_theta2 + sin_theta1*sin_theta2
    w8 = L2*w7
    w9 = L2**2
    w10 = K*w5*w9
    w11 = -K*L1 - K*L2*w3*w5 - M*cos_theta1*g + w0 + w1*w2 - w10*w7 + w3*w6 + w6*w8
    w12 = R*sin_theta1
    w13 = 2*w2
    w14 = L1_dot*theta1_dot
    w15 = L1*w12
    w16 = R*sin_theta2
    w17 = -cos_theta1*sin_theta2 + cos_theta2*sin_theta1
    w18 = L1*L2*w17
    w19 = M*(K*L0*L2*R*sin_theta2*w5 + K*L1*L2*R*sin_theta1*w5 + K*L1*w17*w5*w9 + L1*M*R*sin_theta1*w1 + L1*M*g*sin_theta1 - 2*M*w14*w3 - w10*w16 - w13*w14 - w15*w6 - w18*w6)
    w20 = 1/(M**2*(L1 + w3)**2)
    w21 = L1_dot*w5
    w22 = theta1_dot*w5
    # outputs
    out[0] = theta1_dot
    out[1] = L1_dot
    out[2] = -w20*(M*w11*w12 - w19)
    out[3] = -w20*(w11*(-L1**2*M - M*R**2 - w13*w3) + w12*w19)
    out[4] = w17*w21 + w22*(L1*w7 + w4)
    out[5] = w21*(w3 + w8) - w22*(-L2*w16 + w15 + w18)


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_jacobian(x, p, out):
    """State Jacobian d(dx/dt)/dx of double support.

    Implements: derivative of Eq. 1 and Eq. 2.
    Derived by: derive.lagrange.double_support_accelerations, derive.constraint.leading_rates, differentiated (docs/equations.md).
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s)
    out: shape (6, 6), row = rate
    Total ops: 394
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
    cos_theta1 = cos(theta1)
    cos_theta2 = cos(theta2)
    w0 = R*sin_theta1
    w1 = K*L0
    w2 = K*L1
    w3 = M*g
    w4 = cos_theta1*w3
    w5 = theta1_dot**2
    w6 = M*w5
    w7 = L1*w6
    w8 = R*cos_theta2
    w9 = L2 + w8
    w10 = 1/w9
    w11 = R*cos_theta1
    w12 = w10*w11
    w13 = K*w12
    w14 = sin_theta1*sin_theta2
    w15 = cos_theta1*cos_theta2 + w14
    w16 = L2*w15
    w17 = w1*w10
    w18 = w10*w15
    w19 = L2**2
    w20 = K*w19
    w21 = -L2*w13 + w1*w12 + w1 + w16*w17 - w18*w20 - w2 - w4 + w7
    w22 = M*w21
    w23 = 2*M
    w24 = L1*w23
    w25 = L1_dot*theta1_dot
    w26 = w23*w25
    w27 = L1*w0
    w28 = R*sin_theta2
    w29 = w10*w20
    w30 = cos_theta1*sin_theta2
    w31 = cos_theta2*sin_theta1 - w30
    w32 = w10*w31
    w33 = L1*w32
    w34 = w1*w33
    w35 = M*(K*L0*L2*R*sin_theta2*w10 + K*L1*L2*R*sin_theta1*w10 + K*L1*w10*w19*w31 + L1*M*R*sin_theta1*w5 + L1*M*g*sin_theta1 - L2*w34 - w11*w26 - w17*w27 - w24*w25 - w28*w29)
    w36 = w0*w22 - w35
    w37 = M**2
    w38 = 1/w37
    w39 = L1 + w11
    w40 = w39**(-3)
    w41 = 2*w38*w40
    w42 = w0*w10
    w43 = K*L2
    w44 = w20*w32
    w45 = L2*w32
    w46 = w1*w45
    w47 = sin_theta1*w3 - w0*w17 + w42*w43 + w44 - w46
    w48 = M*w0
    w49 = L2*w2
    w50 = L1*w11
    w51 = w19*w2
    w52 = L1*w15
    w53 = L2*w52
    w54 = -w17*w53 + w18*w51
    w55 = M*(L1*w4 + w0*w26 + w11*w7 + w12*w49 - w17*w50 + w54)
    w56 = w39**(-2)
    w57 = w38*w56
    w58 = -K + M*w5
    w59 = M*(w0*w6 - w26 + w47)
    w60 = w11*w23
    w61 = M*(2*L1*M*R*sin_theta1*theta1_dot - L1_dot*w24 - L1_dot*w60)
    w62 = theta1_dot*w24
    w63 = w56*(-theta1_dot*w60 - w62)/M
    w64 = w9**(-2)
    w65 = w1*w64
    w66 = R**2
    w67 = w30*w66
    w68 = w16*w65
    w69 = w20*w64
    w70 = -w15*w28*w69 + w28*w68 - w43*w64*w67 - w44 + w46 + w65*w67
    w71 = sin_theta2**2
    w72 = L1*w31
    w73 = L2*w72
    w74 = w65*w73
    w75 = M*(K*L0*L2*R*cos_theta2*w10 + K*L0*L2*w64*w66*w71 + K*L1*L2*sin_theta1*sin_theta2*w64*w66 + K*L1*R*sin_theta2*w19*w31*w64 - L1*w14*w65*w66 - w28*w74 - w29*w8 - w54 - w66*w69*w71)
    w76 = 2*K*w10
    w77 = K*L0*w10*w15 + K*L2*R*cos_theta1*w64 + K*w15*w19*w64 - w1*w11*w64 - w13 - w16*w76 - w68
    w78 = L2*w28
    w79 = M*(-w0*w49*w64 + w17*w28 + w2*w42 + 2*w2*w45 + w27*w65 + w28*w69 - w31*w51*w64 - w34 - w65*w78 + w74 - w76*w78)
    w80 = -L1**2*M - M*w66 - w11*w24
    w81 = w0*w35 + w21*w80
    w82 = L1_dot*w18
    w83 = -w82
    w84 = w52 + w8
    w85 = L1_dot*w64
    w86 = w31*w85
    w87 = theta1_dot*w10
    w88 = w87*(-w28 + w72)
    w89 = theta1_dot*w64
    w90 = w84*w89
    w91 = L2*w31 + w0
    w92 = w27 + w73 - w78
    w93 = w11 + w16
    w94 = w85*w93
    w95 = w89*w92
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
    out[2, 0] = -w0*w36*w41 - w57*(w11*w22 + w47*w48 - w55)
    out[2, 1] = 2*w36*w38*w40 - w57*(w48*w58 - w59)
    out[2, 2] = -w57*(2*theta1_dot*w27*w37 - w61)
    out[2, 3] = w63
    out[2, 4] = -w57*(w48*w70 - w75)
    out[2, 5] = -w57*(w48*w77 - w79)
    out[3, 0] = -w0*w41*w81 - w57*(w0*w21*w24 + w0*w55 + w11*w35 + w47*w80)
    out[3, 1] = 2*w38*w40*w81 - w57*(w0*w59 + w21*(-w24 - w60) + w58*w80)
    out[3, 2] = -w57*(w0*w61 + w62*w80)
    out[3, 3] = -w0*w63
    out[3, 4] = -w57*(w0*w75 + w70*w80)
    out[3, 5] = -w57*(w0*w79 + w77*w80)
    out[4, 0] = -theta1_dot*w33 - w83
    out[4, 1] = theta1_dot*w18
    out[4, 2] = w10*w84
    out[4, 3] = w32
    out[4, 4] = w28*w86 + w28*w90 + w83 + w88
    out[4, 5] = -w86 - w90
    out[5, 0] = -L1_dot*w10*w91 - w87*(w50 + w53)
    out[5, 1] = -w87*w91
    out[5, 2] = -w10*w92
    out[5, 3] = w10*w93
    out[5, 4] = L1_dot*w45 + w28*w94 - w28*w95 - w87*(-L2*w8 - w53)
    out[5, 5] = w82 - w88 - w94 + w95


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_parameter_jacobian(x, p, out):
    """Jacobian of ds_rhs with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.lagrange.double_support_accelerations, derive.constraint.leading_rates, differentiated in (R, K, Theta, omega) (docs/equations.md).
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s)
    out: shape (6, 4), column = layout SENS_*
    Total ops: 255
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
    # intermediate terms
    sin_theta1 = sin(theta1)
    sin_theta2 = sin(theta2)
    cos_theta1 = cos(theta1)
    cos_theta2 = cos(theta2)
    w0 = K*L1
    w1 = M*g
    w2 = theta1_dot**2
    w3 = H - R
    w4 = R*cos_theta1
    w5 = R*cos_theta2
    w6 = L2 + w5
    w7 = 1/w6
    w8 = K*w7
    w9 = w4*w8
    w10 = cos_theta1*cos_theta2 + sin_theta1*sin_theta2
    w11 = L2**2
    w12 = w11*w7
    w13 = w10*w12
    w14 = K*L2*w10*w3*w7 + K*R*cos_theta1*w3*w7 - K*w13 + K*w3 + L1*M*w2 - L2*w9 - cos_theta1*w1 - w0
    w15 = M*sin_theta1
    w16 = w14*w15
    w17 = L1*sin_theta1
    w18 = L1_dot*theta1_dot
    w19 = 2*M
    w20 = L1*w19
    w21 = M*w2
    w22 = R*w17
    w23 = L2*w7
    w24 = R*sin_theta1
    w25 = w0*w24
    w26 = sin_theta2*w12
    w27 = K*w26
    w28 = L2*sin_theta2
    w29 = R*w28
    w30 = K*w3
    w31 = w30*w7
    w32 = -cos_theta1*sin_theta2 + cos_theta2*sin_theta1
    w33 = w0*w32
    w34 = L1*w32
    w35 = L2*w34
    w36 = M*(-R*w27 + w1*w17 + w12*w33 - w18*w19*w4 - w18*w20 + w21*w22 - w22*w31 + w23*w25 + w29*w31 - w31*w35)
    w37 = M**(-2)
    w38 = L1 + w4
    w39 = 2*cos_theta1*w37/w38**3
    w40 = cos_theta1*w7
    w41 = w6**(-2)
    w42 = L2*w10
    w43 = cos_theta2*w41
    w44 = w30*w43
    w45 = K*L2*R*cos_theta1*cos_theta2*w41 - K*L2*w40 + K*cos_theta1*w3*w7 + K*cos_theta2*w10*w11*w41 - K - w30*w4*w43 - w42*w44 - w42*w8 - w9
    w46 = R*w15
    w47 = cos_theta1*w19
    w48 = w0*w23
    w49 = w41*w5
    w50 = w30*w49
    w51 = M*(K*sin_theta2*w11*w49 - L2*sin_theta1*w0*w49 + sin_theta1*w48 - w11*w33*w43 + w17*w21 - w17*w31 + w17*w50 - w18*w47 + w25*w7 - w27 + w28*w31 - w28*w50 - w29*w8 + w32*w48 + w35*w44)
    w52 = w37/w38**2
    w53 = H - L1 + L2*w10*w3*w7 + R*cos_theta1*w3*w7 - R - w13 - w23*w4
    w54 = w3*w7
    w55 = M*(-R*w26 + w12*w34 + w22*w23 - w22*w54 + w29*w54 - w35*w54)
    w56 = -L1**2*M - M*R**2 - w20*w4
    w57 = sin_theta1*w36
    w58 = L1_dot*w43
    w59 = theta1_dot*w43
    # outputs
    out[0, 0] = 0
    out[0, 1] = 0
    out[0, 2] = 0
    out[0, 3] = 0
    out[1, 0] = 0
    out[1, 1] = 0
    out[1, 2] = 0
    out[1, 3] = 0
    out[2, 0] = w39*(R*w16 - w36) - w52*(w16 + w45*w46 - w51)
    out[2, 1] = -w52*(w46*w53 - w55)
    out[2, 2] = 0
    out[2, 3] = 0
    out[3, 0] = w39*(R*w57 + w14*w56) - w52*(w14*(-L1*w47 - R*w19) + w24*w51 + w45*w56 + w57)
    out[3, 1] = -w52*(w24*w55 + w53*w56)
    out[3, 2] = 0
    out[3, 3] = 0
    out[4, 0] = cos_theta2*theta1_dot*w7 - w32*w58 - w59*(L1*w10 + w5)
    out[4, 1] = 0
    out[4, 2] = 0
    out[4, 3] = 0
    out[5, 0] = L1_dot*w40 - theta1_dot*w7*(w17 - w28) - w58*(w4 + w42) + w59*(w22 - w29 + w35)
    out[5, 1] = 0
    out[5, 2] = 0
    out[5, 3] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_energy(x, p):
    """Total energy TE in J (kinetic + both springs + gravity).

    Implements: Eq. 4.
    Derived by: derive.kinematics.total_energy (docs/equations.md).
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s)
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


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_energy_parts(x, p, out):
    """Energy partition of double support in J.

    Implements: Eq. 4, term by term (A.1, A.3).
    Derived by: derive.kernels.double_support_energy_parts (docs/equations.md).
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s)
    out: shape (3,): kinetic (J), spring (J), gravitational (J)
    Total ops: 33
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
    w2 = theta1_dot**2
    w3 = L1*cos_theta1
    w4 = w0*w2
    w5 = (1/2)*K
    # outputs
    out[0] = L1**2*w4 + L1_dot**2*w0 + L1_dot*sin_theta1*theta1_dot*w1 + R**2*w4 + w1*w2*w3
    out[1] = w5*(L0 - L1)**2 + w5*(L0 - L2)**2
    out[2] = M*g*(R + w3)


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_events(x, p, out):
    """Guard values of double support.

    Implements: docs/conventions.md events.
    Derived by: derive.kernels.double_support_events (docs/equations.md).
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s)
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


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_event_gradients(x, p, out):
    """Gradients of the double-support guards.

    Implements: docs/conventions.md events.
    Derived by: derive.kernels.double_support_events, differentiated (docs/equations.md).
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s)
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


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_event_parameter_gradients(x, p, out):
    """Jacobian of ds_events with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.kernels.double_support_events, differentiated in (R, K, Theta, omega) (docs/equations.md).
    x: 0: theta1 (rad), 1: L1 (m), 2: theta1_dot (rad/s), 3: L1_dot (m/s), 4: theta2 (rad), 5: L2 (m)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s)
    out: shape (4, 4), column = layout SENS_*
    Total ops: 0
    """
    # inputs
    # outputs
    out[0, 0] = 1
    out[0, 1] = 0
    out[0, 2] = 0
    out[0, 3] = 0
    out[1, 0] = 1
    out[1, 1] = 0
    out[1, 2] = 0
    out[1, 3] = 0
    out[2, 0] = 0
    out[2, 1] = 0
    out[2, 2] = 0
    out[2, 3] = 0
    out[3, 0] = 0
    out[3, 1] = 0
    out[3, 2] = 0
    out[3, 3] = 0
