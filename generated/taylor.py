# Generated from templates/taylor.py.jinja by `python -m derive generate`.
# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is stale.
# sympy 1.14.0, jinja2 3.1.6; symbolic inputs sha256 8bc822ed9ef8e051
"""Taylor coefficients of each phase's motion about a state, by the recurrences of
derive/taylor.py (one row of ``w`` per elementary operation of the phase's right-hand side).

``<phase>_taylor(x, p, order, w)`` fills ``w[:, :order + 1]``; rows 0 .. n-1 are the state's
Taylor coefficients x(t0 + h) = sum_k w[i, k] h^k, the other rows the operations'.  ``w``
must have at least ``<PHASE>_TAYLOR_ROWS`` rows.  Used by rollerwalk/core/taylor.py; no
allocation, so no reference counting.
"""

from math import cos, sin

from numba import njit

SS_TAYLOR_ROWS = 45
DS_TAYLOR_ROWS = 103
FL_TAYLOR_ROWS = 4
SS_ACTUATED_TAYLOR_ROWS = 61
DS_ACTUATED_TAYLOR_ROWS = 137


@njit(cache=True, error_model="numpy", _nrt=False, inline="always")
def _product(w, a, b, k):
    """Coefficient k of row a times row b."""
    acc = 0.0
    for j in range(k + 1):
        acc += w[a, j] * w[b, k - j]
    return acc


@njit(cache=True, error_model="numpy", _nrt=False, inline="always")
def _quotient(w, a, b, r, k):
    """Coefficient k of r = a / b, from r's lower coefficients."""
    acc = w[a, k]
    for j in range(1, k + 1):
        acc -= w[b, j] * w[r, k - j]
    return acc / w[b, 0]


@njit(cache=True, error_model="numpy", _nrt=False, inline="always")
def _reciprocal(c, w, b, r, k):
    """Coefficient k of r = c / b (c a constant), from r's lower coefficients."""
    acc = c if k == 0 else 0.0
    for j in range(1, k + 1):
        acc -= w[b, j] * w[r, k - j]
    return acc / w[b, 0]


@njit(cache=True, error_model="numpy", _nrt=False, inline="always")
def _sin_cos(w, u, s, c, k):
    """Coefficient k of s = sin(u) and c = cos(u)."""
    if k == 0:
        w[s, 0] = sin(w[u, 0])
        w[c, 0] = cos(w[u, 0])
        return
    acc_s = 0.0
    acc_c = 0.0
    for j in range(1, k + 1):
        acc_s += j * w[u, j] * w[c, k - j]
        acc_c += j * w[u, j] * w[s, k - j]
    w[s, k] = acc_s / k
    w[c, k] = -acc_c / k


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_taylor(x, p, order, w):
    """Taylor coefficients 0 .. order of single support about the state ``x``.

    Derived by: derive.kernels.single_support_rhs, decomposed by derive.taylor.taylor_program.
    x: 0: theta, 1: L, 2: theta_dot, 3: L_dot; p: the parameter array; w: (>= SS_TAYLOR_ROWS, > order)
    40 operations per coefficient (13 product, 2 quotient, 18 scale, 1 sin_cos, 6 sum).
    """
    # parameters and the constants of the recurrences
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    L0 = H - R  # m
    c0 = K*R
    c1 = M*g
    c2 = -K*L0*R
    c3 = -2*M
    c4 = M*R*g
    c5 = -2*M*R
    c6 = 1/M
    c7 = 2*R
    c8 = R**2
    c9 = -K
    c10 = -M*g
    c11 = K*L0
    c12 = -g
    c13 = -R
    c14 = M*R
    for i in range(4):
        w[i, 0] = x[i]
    for k in range(order):
        _sin_cos(w, 0, 4, 5, k)  # sin(theta)
        w[6, k] = _product(w, 1, 4, k)
        w[7, k] = c0 * w[6, k]  # K*L*R*sin(theta)
        w[8, k] = c1 * w[6, k]  # L*M*g*sin(theta)
        w[9, k] = c2 * w[4, k]  # -K*L0*R*sin(theta)
        w[10, k] = _product(w, 3, 2, k)
        w[11, k] = _product(w, 10, 1, k)
        w[12, k] = c3 * w[11, k]  # -2*L*L_dot*M*theta_dot
        w[13, k] = _product(w, 5, 4, k)
        w[14, k] = c4 * w[13, k]  # M*R*g*sin(theta)*cos(theta)
        w[15, k] = _product(w, 10, 5, k)
        w[16, k] = c5 * w[15, k]  # -2*L_dot*M*R*theta_dot*cos(theta)
        w[17, k] = w[7, k] + w[8, k] + w[9, k] + w[12, k] + w[14, k] + w[16, k]
        w[18, k] = R * w[5, k]  # R*cos(theta)
        w[19, k] = w[1, k] + w[18, k]  # L + R*cos(theta)
        w[20, k] = _product(w, 19, 19, k)  # (L + R*cos(theta))**2
        w[21, k] = _quotient(w, 17, 20, 21, k)
        w[22, k] = c6 * w[21, k]
        w[23, k] = _product(w, 1, 1, k)  # L**2
        w[24, k] = _product(w, 1, 5, k)
        w[25, k] = c7 * w[24, k]  # 2*L*R*cos(theta)
        w[26, k] = w[23, k] + w[25, k] + (c8 if k == 0 else 0.0)  # L**2 + 2*L*R*cos(theta) + R**2
        w[27, k] = c9 * w[1, k]  # -K*L
        w[28, k] = _product(w, 2, 2, k)  # theta_dot**2
        w[29, k] = _product(w, 1, 28, k)
        w[30, k] = M * w[29, k]  # L*M*theta_dot**2
        w[31, k] = c10 * w[5, k]  # -M*g*cos(theta)
        w[32, k] = w[27, k] + w[30, k] + w[31, k] + (c11 if k == 0 else 0.0)  # -K*L + K*L0 + L*M*theta_dot**2 - M*g*cos(theta)
        w[33, k] = _product(w, 26, 32, k)
        w[34, k] = c12 * w[6, k]  # -L*g*sin(theta)
        w[35, k] = 2 * w[11, k]  # 2*L*L_dot*theta_dot
        w[36, k] = _product(w, 29, 4, k)
        w[37, k] = c13 * w[36, k]  # -L*R*theta_dot**2*sin(theta)
        w[38, k] = c7 * w[15, k]  # 2*L_dot*R*theta_dot*cos(theta)
        w[39, k] = w[34, k] + w[35, k] + w[37, k] + w[38, k]
        w[40, k] = _product(w, 39, 4, k)
        w[41, k] = c14 * w[40, k]
        w[42, k] = w[33, k] + w[41, k]
        w[43, k] = _quotient(w, 42, 20, 43, k)
        w[44, k] = c6 * w[43, k]
        # the state's next coefficient: x_{k+1} = f_k / (k + 1)
        w[0, k + 1] = w[2, k] / (k + 1)
        w[1, k + 1] = w[3, k] / (k + 1)
        w[2, k + 1] = w[22, k] / (k + 1)
        w[3, k + 1] = w[44, k] / (k + 1)


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_taylor(x, p, order, w):
    """Taylor coefficients 0 .. order of double support about the state ``x``.

    Derived by: derive.kernels.double_support_rhs, decomposed by derive.taylor.taylor_program.
    x: 0: theta1, 1: L1, 2: theta1_dot, 3: L1_dot, 4: theta2, 5: L2; p: the parameter array; w: (>= DS_TAYLOR_ROWS, > order)
    95 operations per coefficient (33 product, 16 quotient, 30 scale, 2 sin_cos, 14 sum).
    """
    # parameters and the constants of the recurrences
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    L0 = H - R  # m
    c0 = M*g
    c1 = -2*M
    c2 = M*R
    c3 = -K*R
    c4 = -2*M*R
    c5 = K*L0*R
    c6 = K*R
    c7 = -K*L0*R
    c8 = -K*L0
    c9 = -M
    c10 = -K
    c11 = -M*g
    c12 = K*L0
    c13 = -1/M**2
    c14 = -M*R**2
    c15 = -R
    for i in range(6):
        w[i, 0] = x[i]
    for k in range(order):
        _sin_cos(w, 0, 6, 7, k)  # sin(theta1)
        w[8, k] = _product(w, 1, 6, k)
        w[9, k] = c0 * w[8, k]  # L1*M*g*sin(theta1)
        w[10, k] = _product(w, 3, 2, k)
        w[11, k] = _product(w, 10, 1, k)
        w[12, k] = c1 * w[11, k]  # -2*L1*L1_dot*M*theta1_dot
        w[13, k] = _product(w, 2, 2, k)  # theta1_dot**2
        w[14, k] = _product(w, 1, 13, k)
        w[15, k] = _product(w, 14, 6, k)
        w[16, k] = c2 * w[15, k]  # L1*M*R*theta1_dot**2*sin(theta1)
        w[17, k] = _product(w, 5, 5, k)  # L2**2
        w[18, k] = _product(w, 1, 17, k)
        _sin_cos(w, 4, 19, 20, k)  # cos(theta2)
        w[21, k] = _product(w, 20, 6, k)
        w[22, k] = _product(w, 7, 19, k)
        w[23, k] = -1 * w[22, k]  # -sin(theta2)*cos(theta1)
        w[24, k] = w[21, k] + w[23, k]
        w[25, k] = _product(w, 18, 24, k)
        w[26, k] = R * w[20, k]  # R*cos(theta2)
        w[27, k] = w[5, k] + w[26, k]  # L2 + R*cos(theta2)
        w[28, k] = _quotient(w, 25, 27, 28, k)
        w[29, k] = K * w[28, k]
        w[30, k] = _product(w, 17, 19, k)
        w[31, k] = _quotient(w, 30, 27, 31, k)  # -K*L2**2*R*sin(theta2)/(L2 + R*cos(theta2))
        w[32, k] = c3 * w[31, k]  # -K*L2**2*R*sin(theta2)/(L2 + R*cos(theta2))
        w[33, k] = _product(w, 10, 7, k)
        w[34, k] = c4 * w[33, k]  # -2*L1_dot*M*R*theta1_dot*cos(theta1)
        w[35, k] = _product(w, 5, 19, k)
        w[36, k] = _quotient(w, 35, 27, 36, k)  # K*L0*L2*R*sin(theta2)/(L2 + R*cos(theta2))
        w[37, k] = c5 * w[36, k]  # K*L0*L2*R*sin(theta2)/(L2 + R*cos(theta2))
        w[38, k] = _product(w, 1, 5, k)
        w[39, k] = _product(w, 38, 6, k)
        w[40, k] = _quotient(w, 39, 27, 40, k)  # K*L1*L2*R*sin(theta1)/(L2 + R*cos(theta2))
        w[41, k] = c6 * w[40, k]  # K*L1*L2*R*sin(theta1)/(L2 + R*cos(theta2))
        w[42, k] = _quotient(w, 8, 27, 42, k)  # -K*L0*L1*R*sin(theta1)/(L2 + R*cos(theta2))
        w[43, k] = c7 * w[42, k]  # -K*L0*L1*R*sin(theta1)/(L2 + R*cos(theta2))
        w[44, k] = _product(w, 38, 24, k)
        w[45, k] = _quotient(w, 44, 27, 45, k)
        w[46, k] = c8 * w[45, k]
        w[47, k] = w[9, k] + w[12, k] + w[16, k] + w[29, k] + w[32, k] + w[34, k] + w[37, k] + w[41, k] + w[43, k] + w[46, k]
        w[48, k] = c9 * w[47, k]
        w[49, k] = c10 * w[1, k]  # -K*L1
        w[50, k] = M * w[14, k]  # L1*M*theta1_dot**2
        w[51, k] = c11 * w[7, k]  # -M*g*cos(theta1)
        w[52, k] = _product(w, 7, 20, k)
        w[53, k] = _product(w, 6, 19, k)
        w[54, k] = w[52, k] + w[53, k]
        w[55, k] = _product(w, 17, 54, k)
        w[56, k] = _quotient(w, 55, 27, 56, k)
        w[57, k] = c10 * w[56, k]
        w[58, k] = _quotient(w, 7, 27, 58, k)  # K*L0*R*cos(theta1)/(L2 + R*cos(theta2))
        w[59, k] = c5 * w[58, k]  # K*L0*R*cos(theta1)/(L2 + R*cos(theta2))
        w[60, k] = _product(w, 5, 54, k)
        w[61, k] = _quotient(w, 60, 27, 61, k)
        w[62, k] = c12 * w[61, k]
        w[63, k] = _product(w, 5, 7, k)
        w[64, k] = _quotient(w, 63, 27, 64, k)  # -K*L2*R*cos(theta1)/(L2 + R*cos(theta2))
        w[65, k] = c3 * w[64, k]  # -K*L2*R*cos(theta1)/(L2 + R*cos(theta2))
        w[66, k] = w[49, k] + w[50, k] + w[51, k] + w[57, k] + w[59, k] + w[62, k] + w[65, k] + (c12 if k == 0 else 0.0)
        w[67, k] = _product(w, 66, 6, k)
        w[68, k] = c2 * w[67, k]
        w[69, k] = w[48, k] + w[68, k]
        w[70, k] = R * w[7, k]  # R*cos(theta1)
        w[71, k] = w[1, k] + w[70, k]  # L1 + R*cos(theta1)
        w[72, k] = _product(w, 71, 71, k)  # (L1 + R*cos(theta1))**2
        w[73, k] = _quotient(w, 69, 72, 73, k)
        w[74, k] = c13 * w[73, k]
        w[75, k] = _product(w, 1, 1, k)  # L1**2
        w[76, k] = c9 * w[75, k]  # -L1**2*M
        w[77, k] = _product(w, 1, 7, k)
        w[78, k] = c4 * w[77, k]  # -2*L1*M*R*cos(theta1)
        w[79, k] = w[76, k] + w[78, k] + (c14 if k == 0 else 0.0)  # -L1**2*M - 2*L1*M*R*cos(theta1) - M*R**2
        w[80, k] = _product(w, 79, 66, k)
        w[81, k] = _product(w, 47, 6, k)
        w[82, k] = c2 * w[81, k]
        w[83, k] = w[80, k] + w[82, k]
        w[84, k] = _quotient(w, 83, 72, 84, k)
        w[85, k] = c13 * w[84, k]
        w[86, k] = _product(w, 3, 24, k)
        w[87, k] = _quotient(w, 86, 27, 87, k)
        w[88, k] = _product(w, 1, 54, k)
        w[89, k] = w[26, k] + w[88, k]
        w[90, k] = _product(w, 2, 89, k)
        w[91, k] = _quotient(w, 90, 27, 91, k)
        w[92, k] = w[87, k] + w[91, k]
        w[93, k] = w[70, k] + w[60, k]
        w[94, k] = _product(w, 3, 93, k)
        w[95, k] = _quotient(w, 94, 27, 95, k)
        w[96, k] = R * w[8, k]  # L1*R*sin(theta1)
        w[97, k] = c15 * w[35, k]  # -L2*R*sin(theta2)
        w[98, k] = w[96, k] + w[44, k] + w[97, k]
        w[99, k] = _product(w, 2, 98, k)
        w[100, k] = _quotient(w, 99, 27, 100, k)
        w[101, k] = -1 * w[100, k]
        w[102, k] = w[95, k] + w[101, k]
        # the state's next coefficient: x_{k+1} = f_k / (k + 1)
        w[0, k + 1] = w[2, k] / (k + 1)
        w[1, k + 1] = w[3, k] / (k + 1)
        w[2, k + 1] = w[74, k] / (k + 1)
        w[3, k + 1] = w[85, k] / (k + 1)
        w[4, k + 1] = w[92, k] / (k + 1)
        w[5, k + 1] = w[102, k] / (k + 1)


@njit(cache=True, error_model="numpy", _nrt=False)
def fl_taylor(x, p, order, w):
    """Taylor coefficients 0 .. order of flight about the state ``x``.

    Derived by: derive.flight.flight_rhs, decomposed by derive.taylor.taylor_program.
    x: 0: x, 1: y, 2: x_dot, 3: y_dot; p: the parameter array; w: (>= FL_TAYLOR_ROWS, > order)
    0 operations per coefficient ().
    """
    # parameters and the constants of the recurrences
    g = p[1]
    c0 = -g
    for i in range(4):
        w[i, 0] = x[i]
    for k in range(order):
        # the state's next coefficient: x_{k+1} = f_k / (k + 1)
        w[0, k + 1] = w[2, k] / (k + 1)
        w[1, k + 1] = w[3, k] / (k + 1)
        w[2, k + 1] = (0 if k == 0 else 0.0) / (k + 1)
        w[3, k + 1] = (c0 if k == 0 else 0.0) / (k + 1)


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_actuated_taylor(x, p, order, w):
    """Taylor coefficients 0 .. order of single support with the damped, actuated leg about the state ``x``.

    Derived by: derive.taylor.single_support_actuated_rhs, decomposed by derive.taylor.taylor_program.
    x: 0: theta, 1: L, 2: theta_dot, 3: L_dot; p: the parameter array; w: (>= SS_ACTUATED_TAYLOR_ROWS, > order)
    56 operations per coefficient (16 product, 4 quotient, 24 scale, 1 sin_cos, 11 sum).
    """
    # parameters and the constants of the recurrences
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    damping = p[7]
    hip_torque = p[8]
    L0 = H - R  # m
    c0 = R*damping
    c1 = 1/M
    c2 = K*R
    c3 = M*g
    c4 = -K*L0*R
    c5 = -2*M
    c6 = M*R*g
    c7 = -2*M*R
    c8 = 2*R
    c9 = R**2
    c10 = -K
    c11 = -M*g
    c12 = K*L0
    c13 = -g
    c14 = -R
    c15 = M*R
    c16 = -R*hip_torque
    c17 = -damping
    for i in range(4):
        w[i, 0] = x[i]
    for k in range(order):
        w[4, k] = -1 * w[1, k]  # -L
        w[5, k] = w[4, k] + (L0 if k == 0 else 0.0)  # -L + L0
        w[6, k] = _product(w, 3, 5, k)
        _sin_cos(w, 0, 7, 8, k)  # sin(theta)
        w[9, k] = _product(w, 6, 7, k)
        w[10, k] = c0 * w[9, k]  # L_dot*R*damping*(-L + L0)*sin(theta)
        w[11, k] = w[10, k] + (hip_torque if k == 0 else 0.0)
        w[12, k] = R * w[8, k]  # R*cos(theta)
        w[13, k] = w[1, k] + w[12, k]  # L + R*cos(theta)
        w[14, k] = _product(w, 13, 13, k)  # (L + R*cos(theta))**2
        w[15, k] = _quotient(w, 11, 14, 15, k)
        w[16, k] = c1 * w[15, k]
        w[17, k] = _product(w, 1, 7, k)
        w[18, k] = c2 * w[17, k]  # K*L*R*sin(theta)
        w[19, k] = c3 * w[17, k]  # L*M*g*sin(theta)
        w[20, k] = c4 * w[7, k]  # -K*L0*R*sin(theta)
        w[21, k] = _product(w, 3, 2, k)
        w[22, k] = _product(w, 21, 1, k)
        w[23, k] = c5 * w[22, k]  # -2*L*L_dot*M*theta_dot
        w[24, k] = _product(w, 8, 7, k)
        w[25, k] = c6 * w[24, k]  # M*R*g*sin(theta)*cos(theta)
        w[26, k] = _product(w, 21, 8, k)
        w[27, k] = c7 * w[26, k]  # -2*L_dot*M*R*theta_dot*cos(theta)
        w[28, k] = w[18, k] + w[19, k] + w[20, k] + w[23, k] + w[25, k] + w[27, k]
        w[29, k] = _quotient(w, 28, 14, 29, k)
        w[30, k] = c1 * w[29, k]
        w[31, k] = w[16, k] + w[30, k]
        w[32, k] = _product(w, 1, 1, k)  # L**2
        w[33, k] = _product(w, 1, 8, k)
        w[34, k] = c8 * w[33, k]  # 2*L*R*cos(theta)
        w[35, k] = w[32, k] + w[34, k] + (c9 if k == 0 else 0.0)  # L**2 + 2*L*R*cos(theta) + R**2
        w[36, k] = c10 * w[1, k]  # -K*L
        w[37, k] = _product(w, 2, 2, k)  # theta_dot**2
        w[38, k] = _product(w, 1, 37, k)
        w[39, k] = M * w[38, k]  # L*M*theta_dot**2
        w[40, k] = c11 * w[8, k]  # -M*g*cos(theta)
        w[41, k] = w[36, k] + w[39, k] + w[40, k] + (c12 if k == 0 else 0.0)  # -K*L + K*L0 + L*M*theta_dot**2 - M*g*cos(theta)
        w[42, k] = _product(w, 35, 41, k)
        w[43, k] = c13 * w[17, k]  # -L*g*sin(theta)
        w[44, k] = 2 * w[22, k]  # 2*L*L_dot*theta_dot
        w[45, k] = _product(w, 38, 7, k)
        w[46, k] = c14 * w[45, k]  # -L*R*theta_dot**2*sin(theta)
        w[47, k] = c8 * w[26, k]  # 2*L_dot*R*theta_dot*cos(theta)
        w[48, k] = w[43, k] + w[44, k] + w[46, k] + w[47, k]
        w[49, k] = _product(w, 48, 7, k)
        w[50, k] = c15 * w[49, k]
        w[51, k] = w[42, k] + w[50, k]
        w[52, k] = _quotient(w, 51, 14, 52, k)
        w[53, k] = c1 * w[52, k]
        w[54, k] = c16 * w[7, k]  # -R*hip_torque*sin(theta)
        w[55, k] = _product(w, 6, 35, k)
        w[56, k] = c17 * w[55, k]
        w[57, k] = w[54, k] + w[56, k]
        w[58, k] = _quotient(w, 57, 14, 58, k)
        w[59, k] = c1 * w[58, k]
        w[60, k] = w[53, k] + w[59, k]
        # the state's next coefficient: x_{k+1} = f_k / (k + 1)
        w[0, k + 1] = w[2, k] / (k + 1)
        w[1, k + 1] = w[3, k] / (k + 1)
        w[2, k + 1] = w[31, k] / (k + 1)
        w[3, k + 1] = w[60, k] / (k + 1)


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_actuated_taylor(x, p, order, w):
    """Taylor coefficients 0 .. order of double support with the damped, actuated leg about the state ``x``.

    Derived by: derive.taylor.double_support_actuated_rhs, decomposed by derive.taylor.taylor_program.
    x: 0: theta1, 1: L1, 2: theta1_dot, 3: L1_dot, 4: theta2, 5: L2; p: the parameter array; w: (>= DS_ACTUATED_TAYLOR_ROWS, > order)
    129 operations per coefficient (41 product, 22 quotient, 42 scale, 2 sin_cos, 22 sum).
    """
    # parameters and the constants of the recurrences
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    damping = p[7]
    hip_torque = p[8]
    push_off = p[9]
    L0 = H - R  # m
    c0 = -R
    c1 = -M
    c2 = L0 + push_off
    c3 = -damping
    c4 = K*push_off
    c5 = M*R
    c6 = -1/M**2
    c7 = M*g
    c8 = -2*M
    c9 = -K*R
    c10 = -2*M*R
    c11 = K*L0*R
    c12 = K*R
    c13 = -K*L0*R
    c14 = -K*L0
    c15 = -K
    c16 = -M*g
    c17 = K*L0
    c18 = -M*R**2
    for i in range(6):
        w[i, 0] = x[i]
    for k in range(order):
        _sin_cos(w, 4, 6, 7, k)  # cos(theta2)
        w[8, k] = R * w[7, k]  # R*cos(theta2)
        _sin_cos(w, 0, 9, 10, k)  # cos(theta1)
        w[11, k] = _product(w, 10, 7, k)
        w[12, k] = _product(w, 9, 6, k)
        w[13, k] = w[11, k] + w[12, k]
        w[14, k] = _product(w, 1, 13, k)
        w[15, k] = w[8, k] + w[14, k]
        w[16, k] = w[5, k] + w[8, k]  # L2 + R*cos(theta2)
        w[17, k] = _quotient(w, 15, 16, 17, k)
        w[18, k] = hip_torque * w[17, k]
        w[19, k] = -1 * w[5, k]  # -L2
        w[20, k] = w[19, k] + (L0 if k == 0 else 0.0)  # L0 - L2
        w[21, k] = R * w[10, k]  # R*cos(theta1)
        w[22, k] = _product(w, 5, 13, k)
        w[23, k] = w[21, k] + w[22, k]
        w[24, k] = _product(w, 3, 23, k)
        w[25, k] = _quotient(w, 24, 16, 25, k)
        w[26, k] = _product(w, 1, 9, k)
        w[27, k] = R * w[26, k]  # L1*R*sin(theta1)
        w[28, k] = _product(w, 1, 5, k)
        w[29, k] = _product(w, 7, 9, k)
        w[30, k] = _product(w, 10, 6, k)
        w[31, k] = -1 * w[30, k]  # -sin(theta2)*cos(theta1)
        w[32, k] = w[29, k] + w[31, k]
        w[33, k] = _product(w, 28, 32, k)
        w[34, k] = _product(w, 5, 6, k)
        w[35, k] = c0 * w[34, k]  # -L2*R*sin(theta2)
        w[36, k] = w[27, k] + w[33, k] + w[35, k]
        w[37, k] = _product(w, 2, 36, k)
        w[38, k] = _quotient(w, 37, 16, 38, k)
        w[39, k] = -1 * w[38, k]
        w[40, k] = w[25, k] + w[39, k]
        w[41, k] = _product(w, 20, 40, k)
        w[42, k] = _product(w, 41, 36, k)
        w[43, k] = _quotient(w, 42, 16, 43, k)
        w[44, k] = damping * w[43, k]
        w[45, k] = w[18, k] + w[44, k] + (hip_torque if k == 0 else 0.0)
        w[46, k] = c1 * w[45, k]
        w[47, k] = _quotient(w, 32, 16, 47, k)
        w[48, k] = hip_torque * w[47, k]
        w[49, k] = -1 * w[1, k]  # -L1
        w[50, k] = w[49, k] + (c2 if k == 0 else 0.0)  # L0 - L1 + push_off
        w[51, k] = _product(w, 3, 50, k)
        w[52, k] = c3 * w[51, k]  # -L1_dot*damping*(L0 - L1 + push_off)
        w[53, k] = _product(w, 20, 23, k)
        w[54, k] = _product(w, 53, 40, k)
        w[55, k] = _quotient(w, 54, 16, 55, k)
        w[56, k] = c3 * w[55, k]
        w[57, k] = w[48, k] + w[52, k] + w[56, k] + (c4 if k == 0 else 0.0)
        w[58, k] = _product(w, 57, 9, k)
        w[59, k] = c5 * w[58, k]
        w[60, k] = w[46, k] + w[59, k]
        w[61, k] = w[1, k] + w[21, k]  # L1 + R*cos(theta1)
        w[62, k] = _product(w, 61, 61, k)  # (L1 + R*cos(theta1))**2
        w[63, k] = _quotient(w, 60, 62, 63, k)
        w[64, k] = c6 * w[63, k]
        w[65, k] = c7 * w[26, k]  # L1*M*g*sin(theta1)
        w[66, k] = _product(w, 3, 2, k)
        w[67, k] = _product(w, 66, 1, k)
        w[68, k] = c8 * w[67, k]  # -2*L1*L1_dot*M*theta1_dot
        w[69, k] = _product(w, 2, 2, k)  # theta1_dot**2
        w[70, k] = _product(w, 1, 69, k)
        w[71, k] = _product(w, 70, 9, k)
        w[72, k] = c5 * w[71, k]  # L1*M*R*theta1_dot**2*sin(theta1)
        w[73, k] = _product(w, 5, 5, k)  # L2**2
        w[74, k] = _product(w, 1, 73, k)
        w[75, k] = _product(w, 74, 32, k)
        w[76, k] = _quotient(w, 75, 16, 76, k)
        w[77, k] = K * w[76, k]
        w[78, k] = _product(w, 73, 6, k)
        w[79, k] = _quotient(w, 78, 16, 79, k)  # -K*L2**2*R*sin(theta2)/(L2 + R*cos(theta2))
        w[80, k] = c9 * w[79, k]  # -K*L2**2*R*sin(theta2)/(L2 + R*cos(theta2))
        w[81, k] = _product(w, 66, 10, k)
        w[82, k] = c10 * w[81, k]  # -2*L1_dot*M*R*theta1_dot*cos(theta1)
        w[83, k] = _quotient(w, 34, 16, 83, k)  # K*L0*L2*R*sin(theta2)/(L2 + R*cos(theta2))
        w[84, k] = c11 * w[83, k]  # K*L0*L2*R*sin(theta2)/(L2 + R*cos(theta2))
        w[85, k] = _product(w, 28, 9, k)
        w[86, k] = _quotient(w, 85, 16, 86, k)  # K*L1*L2*R*sin(theta1)/(L2 + R*cos(theta2))
        w[87, k] = c12 * w[86, k]  # K*L1*L2*R*sin(theta1)/(L2 + R*cos(theta2))
        w[88, k] = _quotient(w, 26, 16, 88, k)  # -K*L0*L1*R*sin(theta1)/(L2 + R*cos(theta2))
        w[89, k] = c13 * w[88, k]  # -K*L0*L1*R*sin(theta1)/(L2 + R*cos(theta2))
        w[90, k] = _quotient(w, 33, 16, 90, k)
        w[91, k] = c14 * w[90, k]
        w[92, k] = w[65, k] + w[68, k] + w[72, k] + w[77, k] + w[80, k] + w[82, k] + w[84, k] + w[87, k] + w[89, k] + w[91, k]
        w[93, k] = c1 * w[92, k]
        w[94, k] = c15 * w[1, k]  # -K*L1
        w[95, k] = M * w[70, k]  # L1*M*theta1_dot**2
        w[96, k] = c16 * w[10, k]  # -M*g*cos(theta1)
        w[97, k] = _product(w, 73, 13, k)
        w[98, k] = _quotient(w, 97, 16, 98, k)
        w[99, k] = c15 * w[98, k]
        w[100, k] = _quotient(w, 10, 16, 100, k)  # K*L0*R*cos(theta1)/(L2 + R*cos(theta2))
        w[101, k] = c11 * w[100, k]  # K*L0*R*cos(theta1)/(L2 + R*cos(theta2))
        w[102, k] = _quotient(w, 22, 16, 102, k)
        w[103, k] = c17 * w[102, k]
        w[104, k] = _product(w, 5, 10, k)
        w[105, k] = _quotient(w, 104, 16, 105, k)  # -K*L2*R*cos(theta1)/(L2 + R*cos(theta2))
        w[106, k] = c9 * w[105, k]  # -K*L2*R*cos(theta1)/(L2 + R*cos(theta2))
        w[107, k] = w[94, k] + w[95, k] + w[96, k] + w[99, k] + w[101, k] + w[103, k] + w[106, k] + (c17 if k == 0 else 0.0)
        w[108, k] = _product(w, 107, 9, k)
        w[109, k] = c5 * w[108, k]
        w[110, k] = w[93, k] + w[109, k]
        w[111, k] = _quotient(w, 110, 62, 111, k)
        w[112, k] = c6 * w[111, k]
        w[113, k] = w[64, k] + w[112, k]
        w[114, k] = _product(w, 1, 1, k)  # L1**2
        w[115, k] = c1 * w[114, k]  # -L1**2*M
        w[116, k] = _product(w, 1, 10, k)
        w[117, k] = c10 * w[116, k]  # -2*L1*M*R*cos(theta1)
        w[118, k] = w[115, k] + w[117, k] + (c18 if k == 0 else 0.0)  # -L1**2*M - 2*L1*M*R*cos(theta1) - M*R**2
        w[119, k] = _product(w, 118, 57, k)
        w[120, k] = _product(w, 45, 9, k)
        w[121, k] = c5 * w[120, k]
        w[122, k] = w[119, k] + w[121, k]
        w[123, k] = _quotient(w, 122, 62, 123, k)
        w[124, k] = c6 * w[123, k]
        w[125, k] = _product(w, 118, 107, k)
        w[126, k] = _product(w, 92, 9, k)
        w[127, k] = c5 * w[126, k]
        w[128, k] = w[125, k] + w[127, k]
        w[129, k] = _quotient(w, 128, 62, 129, k)
        w[130, k] = c6 * w[129, k]
        w[131, k] = w[124, k] + w[130, k]
        w[132, k] = _product(w, 3, 32, k)
        w[133, k] = _quotient(w, 132, 16, 133, k)
        w[134, k] = _product(w, 2, 15, k)
        w[135, k] = _quotient(w, 134, 16, 135, k)
        w[136, k] = w[133, k] + w[135, k]
        # the state's next coefficient: x_{k+1} = f_k / (k + 1)
        w[0, k + 1] = w[2, k] / (k + 1)
        w[1, k + 1] = w[3, k] / (k + 1)
        w[2, k + 1] = w[113, k] / (k + 1)
        w[3, k + 1] = w[131, k] / (k + 1)
        w[4, k + 1] = w[136, k] / (k + 1)
        w[5, k + 1] = w[40, k] / (k + 1)
