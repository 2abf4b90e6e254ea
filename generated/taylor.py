# Generated from templates/taylor.py.jinja by `python -m derive generate`.
# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is stale.
# sympy 1.14.0, jinja2 3.1.6; symbolic inputs sha256 b5ec2dc3036372f5
"""Taylor coefficients of each phase's motion about a state, of their tangents and of the
guards along it, by the recurrences of derive/taylor.py (one row of ``w`` per elementary
operation of the phase's right-hand side).

- ``<phase>_taylor(x, p, order, w)`` fills ``w[:, :order + 1]``; rows 0 .. n-1 are the
  state's Taylor coefficients x(t0 + h) = sum_k w[i, k] h^k, the other rows the operations'.
- ``<phase>_taylor_tangents(p, order, w, v, ncol, pcols, dq)``, after it, fills
  ``v[:, :ncol, :order + 1]`` from ``v[0 .. n-1, :ncol, 0]`` = Phi: rows 0 .. n-1 are the
  coefficients of Phi(t0 + h) = dx(t0 + h)/du, the last ``pcols.size`` columns those of the
  parameters ``pcols`` (layout SENS_*, with df/dp); ``dq`` (>= TAYLOR_DERIVATIVES, ncol) is
  work space.
- ``<support>_taylor_guards(t0, p, order, w, gw)``, after the phase's coefficients, fills
  ``gw[e, :order + 1]`` with the coefficients of guard e along the step from time t0 (s).

``w`` and ``v`` need TAYLOR_TABLE_ROWS rows (the guards' rows follow every phase's).  Used
by rollerwalk/core/taylor.py; no allocation, so no reference counting.
"""

from math import cos, sin

from numba import njit

SS_TAYLOR_ROWS = 45
DS_TAYLOR_ROWS = 95
FL_TAYLOR_ROWS = 4
SS_ACTUATED_TAYLOR_ROWS = 59
DS_ACTUATED_TAYLOR_ROWS = 127
SS_TAYLOR_GUARDS = 5
DS_TAYLOR_GUARDS = 4
FL_TAYLOR_GUARDS = 2
#: Rows of a coefficient table of any phase with its guards.
TAYLOR_TABLE_ROWS = 138
#: Rows of the tangents' table of constant derivatives ``dq`` of any phase.
TAYLOR_DERIVATIVES = 19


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


@njit(cache=True, error_model="numpy", _nrt=False, inline="always")
def _sin_cos_linear(w, u, s, c, k):
    """Coefficient k of s = sin(u) and c = cos(u) for a u linear in h (u_j = 0, j > 1)."""
    if k == 0:
        w[s, 0] = sin(w[u, 0])
        w[c, 0] = cos(w[u, 0])
        return
    w[s, k] = w[u, 1] * w[c, k - 1] / k
    w[c, k] = -(w[u, 1] * w[s, k - 1]) / k


@njit(cache=True, error_model="numpy", _nrt=False, inline="always")
def _tangent_product(w, v, a, b, c, k):
    """Coefficient k of the tangent along column c of row a times row b."""
    acc = 0.0
    for j in range(k + 1):
        acc += v[a, c, j] * w[b, k - j] + w[a, j] * v[b, c, k - j]
    return acc


@njit(cache=True, error_model="numpy", _nrt=False, inline="always")
def _tangent_ratio(d_numerator, w, v, b, r, c, k):
    """Coefficient k of the tangent of r = numerator / b, dr = (d numerator - r db) / b, from
    coefficient k of d numerator and dr's lower coefficients."""
    acc = d_numerator
    for j in range(k + 1):
        acc -= w[r, j] * v[b, c, k - j]
    for j in range(1, k + 1):
        acc -= w[b, j] * v[r, c, k - j]
    return acc / w[b, 0]


@njit(cache=True, error_model="numpy", _nrt=False, inline="always")
def _tangent_sin_cos(w, v, u, s, co, c, k):
    """Coefficient k of the tangents of s = sin(u) and co = cos(u): ds = co du, dco = -s du."""
    acc_s = 0.0
    acc_c = 0.0
    for j in range(k + 1):
        acc_s += w[co, j] * v[u, c, k - j]
        acc_c += w[s, j] * v[u, c, k - j]
    v[s, c, k] = acc_s
    v[co, c, k] = -acc_c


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
def ss_taylor_tangents(p, order, w, v, ncol, pcols, dq):
    """Tangents of single support's coefficients along ``ncol`` columns (after
    ``ss_taylor``, from v[0 .. 3, :ncol, 0] = Phi).

    Parameter-dependent constants: c0, c2, c4, c5, R, c7, c8, c9, c11, c13, c14.
    """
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
    # d(constant)/d(parameter) along each parameter column, zero along the state's
    for c in range(ncol):
        for i in range(11):
            dq[i, c] = 0.0
    for j in range(pcols.size):
        c = ncol - pcols.size + j
        column = pcols[j]
        if column == 0:  # R
            dq[0, c] = K
            dq[1, c] = K*R - K*(H - R)
            dq[2, c] = M*g
            dq[3, c] = -2*M
            dq[4, c] = 1
            dq[5, c] = 2
            dq[6, c] = 2*R
            dq[8, c] = -K
            dq[9, c] = -1
            dq[10, c] = M
        elif column == 1:  # K
            dq[0, c] = R
            dq[1, c] = -R*(H - R)
            dq[7, c] = -1
            dq[8, c] = H - R
    for c in range(ncol):
        for k in range(order):
            _tangent_sin_cos(w, v, 0, 4, 5, c, k)
            v[6, c, k] = _tangent_product(w, v, 1, 4, c, k)
            v[7, c, k] = c0 * v[6, c, k] + dq[0, c] * w[6, k]
            v[8, c, k] = c1 * v[6, c, k]
            v[9, c, k] = c2 * v[4, c, k] + dq[1, c] * w[4, k]
            v[10, c, k] = _tangent_product(w, v, 3, 2, c, k)
            v[11, c, k] = _tangent_product(w, v, 10, 1, c, k)
            v[12, c, k] = c3 * v[11, c, k]
            v[13, c, k] = _tangent_product(w, v, 5, 4, c, k)
            v[14, c, k] = c4 * v[13, c, k] + dq[2, c] * w[13, k]
            v[15, c, k] = _tangent_product(w, v, 10, 5, c, k)
            v[16, c, k] = c5 * v[15, c, k] + dq[3, c] * w[15, k]
            v[17, c, k] = v[7, c, k] + v[8, c, k] + v[9, c, k] + v[12, c, k] + v[14, c, k] + v[16, c, k]
            v[18, c, k] = R * v[5, c, k] + dq[4, c] * w[5, k]
            v[19, c, k] = v[1, c, k] + v[18, c, k]
            v[20, c, k] = _tangent_product(w, v, 19, 19, c, k)
            v[21, c, k] = _tangent_ratio(v[17, c, k], w, v, 20, 21, c, k)
            v[22, c, k] = c6 * v[21, c, k]
            v[23, c, k] = _tangent_product(w, v, 1, 1, c, k)
            v[24, c, k] = _tangent_product(w, v, 1, 5, c, k)
            v[25, c, k] = c7 * v[24, c, k] + dq[5, c] * w[24, k]
            v[26, c, k] = v[23, c, k] + v[25, c, k] + (dq[6, c] if k == 0 else 0.0)
            v[27, c, k] = c9 * v[1, c, k] + dq[7, c] * w[1, k]
            v[28, c, k] = _tangent_product(w, v, 2, 2, c, k)
            v[29, c, k] = _tangent_product(w, v, 1, 28, c, k)
            v[30, c, k] = M * v[29, c, k]
            v[31, c, k] = c10 * v[5, c, k]
            v[32, c, k] = v[27, c, k] + v[30, c, k] + v[31, c, k] + (dq[8, c] if k == 0 else 0.0)
            v[33, c, k] = _tangent_product(w, v, 26, 32, c, k)
            v[34, c, k] = c12 * v[6, c, k]
            v[35, c, k] = 2 * v[11, c, k]
            v[36, c, k] = _tangent_product(w, v, 29, 4, c, k)
            v[37, c, k] = c13 * v[36, c, k] + dq[9, c] * w[36, k]
            v[38, c, k] = c7 * v[15, c, k] + dq[5, c] * w[15, k]
            v[39, c, k] = v[34, c, k] + v[35, c, k] + v[37, c, k] + v[38, c, k]
            v[40, c, k] = _tangent_product(w, v, 39, 4, c, k)
            v[41, c, k] = c14 * v[40, c, k] + dq[10, c] * w[40, k]
            v[42, c, k] = v[33, c, k] + v[41, c, k]
            v[43, c, k] = _tangent_ratio(v[42, c, k], w, v, 20, 43, c, k)
            v[44, c, k] = c6 * v[43, c, k]
            v[0, c, k + 1] = v[2, c, k] / (k + 1)
            v[1, c, k + 1] = v[3, c, k] / (k + 1)
            v[2, c, k + 1] = v[22, c, k] / (k + 1)
            v[3, c, k + 1] = v[44, c, k] / (k + 1)


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_taylor(x, p, order, w):
    """Taylor coefficients 0 .. order of double support about the state ``x``.

    Derived by: derive.kernels.double_support_rhs, decomposed by derive.taylor.taylor_program.
    x: 0: theta1, 1: L1, 2: theta1_dot, 3: L1_dot, 4: theta2, 5: L2; p: the parameter array; w: (>= DS_TAYLOR_ROWS, > order)
    87 operations per coefficient (33 product, 6 quotient, 30 scale, 2 sin_cos, 16 sum).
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
    c3 = -2*M*R
    c4 = -K*R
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
        w[17, k] = _product(w, 10, 7, k)
        w[18, k] = c3 * w[17, k]  # -2*L1_dot*M*R*theta1_dot*cos(theta1)
        w[19, k] = _product(w, 5, 5, k)  # L2**2
        w[20, k] = _product(w, 1, 19, k)
        _sin_cos(w, 4, 21, 22, k)  # cos(theta2)
        w[23, k] = _product(w, 22, 6, k)
        w[24, k] = _product(w, 7, 21, k)
        w[25, k] = -1 * w[24, k]  # -sin(theta2)*cos(theta1)
        w[26, k] = w[23, k] + w[25, k]
        w[27, k] = _product(w, 20, 26, k)
        w[28, k] = K * w[27, k]
        w[29, k] = _product(w, 19, 21, k)
        w[30, k] = c4 * w[29, k]  # -K*L2**2*R*sin(theta2)
        w[31, k] = _product(w, 5, 21, k)
        w[32, k] = c5 * w[31, k]  # K*L0*L2*R*sin(theta2)
        w[33, k] = _product(w, 1, 5, k)
        w[34, k] = _product(w, 33, 6, k)
        w[35, k] = c6 * w[34, k]  # K*L1*L2*R*sin(theta1)
        w[36, k] = c7 * w[8, k]  # -K*L0*L1*R*sin(theta1)
        w[37, k] = _product(w, 33, 26, k)
        w[38, k] = c8 * w[37, k]
        w[39, k] = w[28, k] + w[30, k] + w[32, k] + w[35, k] + w[36, k] + w[38, k]
        w[40, k] = R * w[22, k]  # R*cos(theta2)
        w[41, k] = w[5, k] + w[40, k]  # L2 + R*cos(theta2)
        w[42, k] = _quotient(w, 39, 41, 42, k)
        w[43, k] = w[9, k] + w[12, k] + w[16, k] + w[18, k] + w[42, k]
        w[44, k] = c9 * w[43, k]
        w[45, k] = c10 * w[1, k]  # -K*L1
        w[46, k] = M * w[14, k]  # L1*M*theta1_dot**2
        w[47, k] = c11 * w[7, k]  # -M*g*cos(theta1)
        w[48, k] = _product(w, 7, 22, k)
        w[49, k] = _product(w, 6, 21, k)
        w[50, k] = w[48, k] + w[49, k]
        w[51, k] = _product(w, 19, 50, k)
        w[52, k] = c10 * w[51, k]
        w[53, k] = c5 * w[7, k]  # K*L0*R*cos(theta1)
        w[54, k] = _product(w, 5, 50, k)
        w[55, k] = c12 * w[54, k]
        w[56, k] = _product(w, 5, 7, k)
        w[57, k] = c4 * w[56, k]  # -K*L2*R*cos(theta1)
        w[58, k] = w[52, k] + w[53, k] + w[55, k] + w[57, k]
        w[59, k] = _quotient(w, 58, 41, 59, k)
        w[60, k] = w[45, k] + w[46, k] + w[47, k] + w[59, k] + (c12 if k == 0 else 0.0)
        w[61, k] = _product(w, 60, 6, k)
        w[62, k] = c2 * w[61, k]
        w[63, k] = w[44, k] + w[62, k]
        w[64, k] = R * w[7, k]  # R*cos(theta1)
        w[65, k] = w[1, k] + w[64, k]  # L1 + R*cos(theta1)
        w[66, k] = _product(w, 65, 65, k)  # (L1 + R*cos(theta1))**2
        w[67, k] = _quotient(w, 63, 66, 67, k)
        w[68, k] = c13 * w[67, k]
        w[69, k] = _product(w, 1, 1, k)  # L1**2
        w[70, k] = c9 * w[69, k]  # -L1**2*M
        w[71, k] = _product(w, 1, 7, k)
        w[72, k] = c3 * w[71, k]  # -2*L1*M*R*cos(theta1)
        w[73, k] = w[70, k] + w[72, k] + (c14 if k == 0 else 0.0)  # -L1**2*M - 2*L1*M*R*cos(theta1) - M*R**2
        w[74, k] = _product(w, 73, 60, k)
        w[75, k] = _product(w, 43, 6, k)
        w[76, k] = c2 * w[75, k]
        w[77, k] = w[74, k] + w[76, k]
        w[78, k] = _quotient(w, 77, 66, 78, k)
        w[79, k] = c13 * w[78, k]
        w[80, k] = _product(w, 3, 26, k)
        w[81, k] = _product(w, 1, 50, k)
        w[82, k] = w[40, k] + w[81, k]
        w[83, k] = _product(w, 2, 82, k)
        w[84, k] = w[80, k] + w[83, k]
        w[85, k] = _quotient(w, 84, 41, 85, k)
        w[86, k] = w[64, k] + w[54, k]
        w[87, k] = _product(w, 3, 86, k)
        w[88, k] = R * w[8, k]  # L1*R*sin(theta1)
        w[89, k] = c15 * w[31, k]  # -L2*R*sin(theta2)
        w[90, k] = w[88, k] + w[37, k] + w[89, k]
        w[91, k] = _product(w, 2, 90, k)
        w[92, k] = -1 * w[91, k]
        w[93, k] = w[87, k] + w[92, k]
        w[94, k] = _quotient(w, 93, 41, 94, k)
        # the state's next coefficient: x_{k+1} = f_k / (k + 1)
        w[0, k + 1] = w[2, k] / (k + 1)
        w[1, k + 1] = w[3, k] / (k + 1)
        w[2, k + 1] = w[68, k] / (k + 1)
        w[3, k + 1] = w[79, k] / (k + 1)
        w[4, k + 1] = w[85, k] / (k + 1)
        w[5, k + 1] = w[94, k] / (k + 1)


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_taylor_tangents(p, order, w, v, ncol, pcols, dq):
    """Tangents of double support's coefficients along ``ncol`` columns (after
    ``ds_taylor``, from v[0 .. 5, :ncol, 0] = Phi).

    Parameter-dependent constants: c2, c3, K, c4, c5, c6, c7, c8, R, c10, c12, c14, c15.
    """
    M = p[0]
    g = p[1]
    H = p[2]
    R = p[3]
    K = p[4]
    L0 = H - R  # m
    c0 = M*g
    c1 = -2*M
    c2 = M*R
    c3 = -2*M*R
    c4 = -K*R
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
    # d(constant)/d(parameter) along each parameter column, zero along the state's
    for c in range(ncol):
        for i in range(13):
            dq[i, c] = 0.0
    for j in range(pcols.size):
        c = ncol - pcols.size + j
        column = pcols[j]
        if column == 0:  # R
            dq[0, c] = M
            dq[1, c] = -2*M
            dq[3, c] = -K
            dq[4, c] = -K*R + K*(H - R)
            dq[5, c] = K
            dq[6, c] = K*R - K*(H - R)
            dq[7, c] = K
            dq[8, c] = 1
            dq[10, c] = -K
            dq[11, c] = -2*M*R
            dq[12, c] = -1
        elif column == 1:  # K
            dq[2, c] = 1
            dq[3, c] = -R
            dq[4, c] = R*(H - R)
            dq[5, c] = R
            dq[6, c] = -R*(H - R)
            dq[7, c] = -H + R
            dq[9, c] = -1
            dq[10, c] = H - R
    for c in range(ncol):
        for k in range(order):
            _tangent_sin_cos(w, v, 0, 6, 7, c, k)
            v[8, c, k] = _tangent_product(w, v, 1, 6, c, k)
            v[9, c, k] = c0 * v[8, c, k]
            v[10, c, k] = _tangent_product(w, v, 3, 2, c, k)
            v[11, c, k] = _tangent_product(w, v, 10, 1, c, k)
            v[12, c, k] = c1 * v[11, c, k]
            v[13, c, k] = _tangent_product(w, v, 2, 2, c, k)
            v[14, c, k] = _tangent_product(w, v, 1, 13, c, k)
            v[15, c, k] = _tangent_product(w, v, 14, 6, c, k)
            v[16, c, k] = c2 * v[15, c, k] + dq[0, c] * w[15, k]
            v[17, c, k] = _tangent_product(w, v, 10, 7, c, k)
            v[18, c, k] = c3 * v[17, c, k] + dq[1, c] * w[17, k]
            v[19, c, k] = _tangent_product(w, v, 5, 5, c, k)
            v[20, c, k] = _tangent_product(w, v, 1, 19, c, k)
            _tangent_sin_cos(w, v, 4, 21, 22, c, k)
            v[23, c, k] = _tangent_product(w, v, 22, 6, c, k)
            v[24, c, k] = _tangent_product(w, v, 7, 21, c, k)
            v[25, c, k] = -1 * v[24, c, k]
            v[26, c, k] = v[23, c, k] + v[25, c, k]
            v[27, c, k] = _tangent_product(w, v, 20, 26, c, k)
            v[28, c, k] = K * v[27, c, k] + dq[2, c] * w[27, k]
            v[29, c, k] = _tangent_product(w, v, 19, 21, c, k)
            v[30, c, k] = c4 * v[29, c, k] + dq[3, c] * w[29, k]
            v[31, c, k] = _tangent_product(w, v, 5, 21, c, k)
            v[32, c, k] = c5 * v[31, c, k] + dq[4, c] * w[31, k]
            v[33, c, k] = _tangent_product(w, v, 1, 5, c, k)
            v[34, c, k] = _tangent_product(w, v, 33, 6, c, k)
            v[35, c, k] = c6 * v[34, c, k] + dq[5, c] * w[34, k]
            v[36, c, k] = c7 * v[8, c, k] + dq[6, c] * w[8, k]
            v[37, c, k] = _tangent_product(w, v, 33, 26, c, k)
            v[38, c, k] = c8 * v[37, c, k] + dq[7, c] * w[37, k]
            v[39, c, k] = v[28, c, k] + v[30, c, k] + v[32, c, k] + v[35, c, k] + v[36, c, k] + v[38, c, k]
            v[40, c, k] = R * v[22, c, k] + dq[8, c] * w[22, k]
            v[41, c, k] = v[5, c, k] + v[40, c, k]
            v[42, c, k] = _tangent_ratio(v[39, c, k], w, v, 41, 42, c, k)
            v[43, c, k] = v[9, c, k] + v[12, c, k] + v[16, c, k] + v[18, c, k] + v[42, c, k]
            v[44, c, k] = c9 * v[43, c, k]
            v[45, c, k] = c10 * v[1, c, k] + dq[9, c] * w[1, k]
            v[46, c, k] = M * v[14, c, k]
            v[47, c, k] = c11 * v[7, c, k]
            v[48, c, k] = _tangent_product(w, v, 7, 22, c, k)
            v[49, c, k] = _tangent_product(w, v, 6, 21, c, k)
            v[50, c, k] = v[48, c, k] + v[49, c, k]
            v[51, c, k] = _tangent_product(w, v, 19, 50, c, k)
            v[52, c, k] = c10 * v[51, c, k] + dq[9, c] * w[51, k]
            v[53, c, k] = c5 * v[7, c, k] + dq[4, c] * w[7, k]
            v[54, c, k] = _tangent_product(w, v, 5, 50, c, k)
            v[55, c, k] = c12 * v[54, c, k] + dq[10, c] * w[54, k]
            v[56, c, k] = _tangent_product(w, v, 5, 7, c, k)
            v[57, c, k] = c4 * v[56, c, k] + dq[3, c] * w[56, k]
            v[58, c, k] = v[52, c, k] + v[53, c, k] + v[55, c, k] + v[57, c, k]
            v[59, c, k] = _tangent_ratio(v[58, c, k], w, v, 41, 59, c, k)
            v[60, c, k] = v[45, c, k] + v[46, c, k] + v[47, c, k] + v[59, c, k] + (dq[10, c] if k == 0 else 0.0)
            v[61, c, k] = _tangent_product(w, v, 60, 6, c, k)
            v[62, c, k] = c2 * v[61, c, k] + dq[0, c] * w[61, k]
            v[63, c, k] = v[44, c, k] + v[62, c, k]
            v[64, c, k] = R * v[7, c, k] + dq[8, c] * w[7, k]
            v[65, c, k] = v[1, c, k] + v[64, c, k]
            v[66, c, k] = _tangent_product(w, v, 65, 65, c, k)
            v[67, c, k] = _tangent_ratio(v[63, c, k], w, v, 66, 67, c, k)
            v[68, c, k] = c13 * v[67, c, k]
            v[69, c, k] = _tangent_product(w, v, 1, 1, c, k)
            v[70, c, k] = c9 * v[69, c, k]
            v[71, c, k] = _tangent_product(w, v, 1, 7, c, k)
            v[72, c, k] = c3 * v[71, c, k] + dq[1, c] * w[71, k]
            v[73, c, k] = v[70, c, k] + v[72, c, k] + (dq[11, c] if k == 0 else 0.0)
            v[74, c, k] = _tangent_product(w, v, 73, 60, c, k)
            v[75, c, k] = _tangent_product(w, v, 43, 6, c, k)
            v[76, c, k] = c2 * v[75, c, k] + dq[0, c] * w[75, k]
            v[77, c, k] = v[74, c, k] + v[76, c, k]
            v[78, c, k] = _tangent_ratio(v[77, c, k], w, v, 66, 78, c, k)
            v[79, c, k] = c13 * v[78, c, k]
            v[80, c, k] = _tangent_product(w, v, 3, 26, c, k)
            v[81, c, k] = _tangent_product(w, v, 1, 50, c, k)
            v[82, c, k] = v[40, c, k] + v[81, c, k]
            v[83, c, k] = _tangent_product(w, v, 2, 82, c, k)
            v[84, c, k] = v[80, c, k] + v[83, c, k]
            v[85, c, k] = _tangent_ratio(v[84, c, k], w, v, 41, 85, c, k)
            v[86, c, k] = v[64, c, k] + v[54, c, k]
            v[87, c, k] = _tangent_product(w, v, 3, 86, c, k)
            v[88, c, k] = R * v[8, c, k] + dq[8, c] * w[8, k]
            v[89, c, k] = c15 * v[31, c, k] + dq[12, c] * w[31, k]
            v[90, c, k] = v[88, c, k] + v[37, c, k] + v[89, c, k]
            v[91, c, k] = _tangent_product(w, v, 2, 90, c, k)
            v[92, c, k] = -1 * v[91, c, k]
            v[93, c, k] = v[87, c, k] + v[92, c, k]
            v[94, c, k] = _tangent_ratio(v[93, c, k], w, v, 41, 94, c, k)
            v[0, c, k + 1] = v[2, c, k] / (k + 1)
            v[1, c, k + 1] = v[3, c, k] / (k + 1)
            v[2, c, k + 1] = v[68, c, k] / (k + 1)
            v[3, c, k + 1] = v[79, c, k] / (k + 1)
            v[4, c, k + 1] = v[85, c, k] / (k + 1)
            v[5, c, k + 1] = v[94, c, k] / (k + 1)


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
def fl_taylor_tangents(p, order, w, v, ncol, pcols, dq):
    """Tangents of flight's coefficients along ``ncol`` columns (after
    ``fl_taylor``, from v[0 .. 3, :ncol, 0] = Phi).

    Parameter-dependent constants: none.
    """
    g = p[1]
    c0 = -g
    for c in range(ncol):
        for k in range(order):
            v[0, c, k + 1] = v[2, c, k] / (k + 1)
            v[1, c, k + 1] = v[3, c, k] / (k + 1)
            v[2, c, k + 1] = 0.0
            v[3, c, k + 1] = 0.0


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_actuated_taylor(x, p, order, w):
    """Taylor coefficients 0 .. order of single support with the damped, actuated leg about the state ``x``.

    Derived by: derive.taylor.single_support_actuated_rhs, decomposed by derive.taylor.taylor_program.
    x: 0: theta, 1: L, 2: theta_dot, 3: L_dot; p: the parameter array; w: (>= SS_ACTUATED_TAYLOR_ROWS, > order)
    54 operations per coefficient (16 product, 2 quotient, 24 scale, 1 sin_cos, 11 sum).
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
        w[12, k] = c1 * w[11, k]
        w[13, k] = _product(w, 1, 7, k)
        w[14, k] = c2 * w[13, k]  # K*L*R*sin(theta)
        w[15, k] = c3 * w[13, k]  # L*M*g*sin(theta)
        w[16, k] = c4 * w[7, k]  # -K*L0*R*sin(theta)
        w[17, k] = _product(w, 3, 2, k)
        w[18, k] = _product(w, 17, 1, k)
        w[19, k] = c5 * w[18, k]  # -2*L*L_dot*M*theta_dot
        w[20, k] = _product(w, 8, 7, k)
        w[21, k] = c6 * w[20, k]  # M*R*g*sin(theta)*cos(theta)
        w[22, k] = _product(w, 17, 8, k)
        w[23, k] = c7 * w[22, k]  # -2*L_dot*M*R*theta_dot*cos(theta)
        w[24, k] = w[14, k] + w[15, k] + w[16, k] + w[19, k] + w[21, k] + w[23, k]
        w[25, k] = c1 * w[24, k]
        w[26, k] = w[12, k] + w[25, k]
        w[27, k] = R * w[8, k]  # R*cos(theta)
        w[28, k] = w[1, k] + w[27, k]  # L + R*cos(theta)
        w[29, k] = _product(w, 28, 28, k)  # (L + R*cos(theta))**2
        w[30, k] = _quotient(w, 26, 29, 30, k)
        w[31, k] = _product(w, 1, 1, k)  # L**2
        w[32, k] = _product(w, 1, 8, k)
        w[33, k] = c8 * w[32, k]  # 2*L*R*cos(theta)
        w[34, k] = w[31, k] + w[33, k] + (c9 if k == 0 else 0.0)  # L**2 + 2*L*R*cos(theta) + R**2
        w[35, k] = c10 * w[1, k]  # -K*L
        w[36, k] = _product(w, 2, 2, k)  # theta_dot**2
        w[37, k] = _product(w, 1, 36, k)
        w[38, k] = M * w[37, k]  # L*M*theta_dot**2
        w[39, k] = c11 * w[8, k]  # -M*g*cos(theta)
        w[40, k] = w[35, k] + w[38, k] + w[39, k] + (c12 if k == 0 else 0.0)  # -K*L + K*L0 + L*M*theta_dot**2 - M*g*cos(theta)
        w[41, k] = _product(w, 34, 40, k)
        w[42, k] = c13 * w[13, k]  # -L*g*sin(theta)
        w[43, k] = 2 * w[18, k]  # 2*L*L_dot*theta_dot
        w[44, k] = _product(w, 37, 7, k)
        w[45, k] = c14 * w[44, k]  # -L*R*theta_dot**2*sin(theta)
        w[46, k] = c8 * w[22, k]  # 2*L_dot*R*theta_dot*cos(theta)
        w[47, k] = w[42, k] + w[43, k] + w[45, k] + w[46, k]
        w[48, k] = _product(w, 47, 7, k)
        w[49, k] = c15 * w[48, k]
        w[50, k] = w[41, k] + w[49, k]
        w[51, k] = c1 * w[50, k]
        w[52, k] = c16 * w[7, k]  # -R*hip_torque*sin(theta)
        w[53, k] = _product(w, 6, 34, k)
        w[54, k] = c17 * w[53, k]
        w[55, k] = w[52, k] + w[54, k]
        w[56, k] = c1 * w[55, k]
        w[57, k] = w[51, k] + w[56, k]
        w[58, k] = _quotient(w, 57, 29, 58, k)
        # the state's next coefficient: x_{k+1} = f_k / (k + 1)
        w[0, k + 1] = w[2, k] / (k + 1)
        w[1, k + 1] = w[3, k] / (k + 1)
        w[2, k + 1] = w[30, k] / (k + 1)
        w[3, k + 1] = w[58, k] / (k + 1)


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_actuated_taylor_tangents(p, order, w, v, ncol, pcols, dq):
    """Tangents of single support with the damped, actuated leg's coefficients along ``ncol`` columns (after
    ``ss_actuated_taylor``, from v[0 .. 3, :ncol, 0] = Phi).

    Parameter-dependent constants: L0, c0, hip_torque, c2, c4, c6, c7, R, c8, c9, c10, c12, c14, c15, c16, c17.
    """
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
    # d(constant)/d(parameter) along each parameter column, zero along the state's
    for c in range(ncol):
        for i in range(16):
            dq[i, c] = 0.0
    for j in range(pcols.size):
        c = ncol - pcols.size + j
        column = pcols[j]
        if column == 0:  # R
            dq[0, c] = -1
            dq[1, c] = damping
            dq[3, c] = K
            dq[4, c] = K*R - K*(H - R)
            dq[5, c] = M*g
            dq[6, c] = -2*M
            dq[7, c] = 1
            dq[8, c] = 2
            dq[9, c] = 2*R
            dq[11, c] = -K
            dq[12, c] = -1
            dq[13, c] = M
            dq[14, c] = -hip_torque
        elif column == 1:  # K
            dq[3, c] = R
            dq[4, c] = -R*(H - R)
            dq[10, c] = -1
            dq[11, c] = H - R
        elif column == 4:  # damping
            dq[1, c] = R
            dq[15, c] = -1
        elif column == 5:  # hip_torque
            dq[2, c] = 1
            dq[14, c] = -R
    for c in range(ncol):
        for k in range(order):
            v[4, c, k] = -1 * v[1, c, k]
            v[5, c, k] = v[4, c, k] + (dq[0, c] if k == 0 else 0.0)
            v[6, c, k] = _tangent_product(w, v, 3, 5, c, k)
            _tangent_sin_cos(w, v, 0, 7, 8, c, k)
            v[9, c, k] = _tangent_product(w, v, 6, 7, c, k)
            v[10, c, k] = c0 * v[9, c, k] + dq[1, c] * w[9, k]
            v[11, c, k] = v[10, c, k] + (dq[2, c] if k == 0 else 0.0)
            v[12, c, k] = c1 * v[11, c, k]
            v[13, c, k] = _tangent_product(w, v, 1, 7, c, k)
            v[14, c, k] = c2 * v[13, c, k] + dq[3, c] * w[13, k]
            v[15, c, k] = c3 * v[13, c, k]
            v[16, c, k] = c4 * v[7, c, k] + dq[4, c] * w[7, k]
            v[17, c, k] = _tangent_product(w, v, 3, 2, c, k)
            v[18, c, k] = _tangent_product(w, v, 17, 1, c, k)
            v[19, c, k] = c5 * v[18, c, k]
            v[20, c, k] = _tangent_product(w, v, 8, 7, c, k)
            v[21, c, k] = c6 * v[20, c, k] + dq[5, c] * w[20, k]
            v[22, c, k] = _tangent_product(w, v, 17, 8, c, k)
            v[23, c, k] = c7 * v[22, c, k] + dq[6, c] * w[22, k]
            v[24, c, k] = v[14, c, k] + v[15, c, k] + v[16, c, k] + v[19, c, k] + v[21, c, k] + v[23, c, k]
            v[25, c, k] = c1 * v[24, c, k]
            v[26, c, k] = v[12, c, k] + v[25, c, k]
            v[27, c, k] = R * v[8, c, k] + dq[7, c] * w[8, k]
            v[28, c, k] = v[1, c, k] + v[27, c, k]
            v[29, c, k] = _tangent_product(w, v, 28, 28, c, k)
            v[30, c, k] = _tangent_ratio(v[26, c, k], w, v, 29, 30, c, k)
            v[31, c, k] = _tangent_product(w, v, 1, 1, c, k)
            v[32, c, k] = _tangent_product(w, v, 1, 8, c, k)
            v[33, c, k] = c8 * v[32, c, k] + dq[8, c] * w[32, k]
            v[34, c, k] = v[31, c, k] + v[33, c, k] + (dq[9, c] if k == 0 else 0.0)
            v[35, c, k] = c10 * v[1, c, k] + dq[10, c] * w[1, k]
            v[36, c, k] = _tangent_product(w, v, 2, 2, c, k)
            v[37, c, k] = _tangent_product(w, v, 1, 36, c, k)
            v[38, c, k] = M * v[37, c, k]
            v[39, c, k] = c11 * v[8, c, k]
            v[40, c, k] = v[35, c, k] + v[38, c, k] + v[39, c, k] + (dq[11, c] if k == 0 else 0.0)
            v[41, c, k] = _tangent_product(w, v, 34, 40, c, k)
            v[42, c, k] = c13 * v[13, c, k]
            v[43, c, k] = 2 * v[18, c, k]
            v[44, c, k] = _tangent_product(w, v, 37, 7, c, k)
            v[45, c, k] = c14 * v[44, c, k] + dq[12, c] * w[44, k]
            v[46, c, k] = c8 * v[22, c, k] + dq[8, c] * w[22, k]
            v[47, c, k] = v[42, c, k] + v[43, c, k] + v[45, c, k] + v[46, c, k]
            v[48, c, k] = _tangent_product(w, v, 47, 7, c, k)
            v[49, c, k] = c15 * v[48, c, k] + dq[13, c] * w[48, k]
            v[50, c, k] = v[41, c, k] + v[49, c, k]
            v[51, c, k] = c1 * v[50, c, k]
            v[52, c, k] = c16 * v[7, c, k] + dq[14, c] * w[7, k]
            v[53, c, k] = _tangent_product(w, v, 6, 34, c, k)
            v[54, c, k] = c17 * v[53, c, k] + dq[15, c] * w[53, k]
            v[55, c, k] = v[52, c, k] + v[54, c, k]
            v[56, c, k] = c1 * v[55, c, k]
            v[57, c, k] = v[51, c, k] + v[56, c, k]
            v[58, c, k] = _tangent_ratio(v[57, c, k], w, v, 29, 58, c, k)
            v[0, c, k + 1] = v[2, c, k] / (k + 1)
            v[1, c, k + 1] = v[3, c, k] / (k + 1)
            v[2, c, k + 1] = v[30, c, k] / (k + 1)
            v[3, c, k + 1] = v[58, c, k] / (k + 1)


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_actuated_taylor(x, p, order, w):
    """Taylor coefficients 0 .. order of double support with the damped, actuated leg about the state ``x``.

    Derived by: derive.taylor.double_support_actuated_rhs, decomposed by derive.taylor.taylor_program.
    x: 0: theta1, 1: L1, 2: theta1_dot, 3: L1_dot, 4: theta2, 5: L2; p: the parameter array; w: (>= DS_ACTUATED_TAYLOR_ROWS, > order)
    119 operations per coefficient (41 product, 8 quotient, 42 scale, 2 sin_cos, 26 sum).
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
    c2 = -damping
    c3 = L0 + push_off
    c4 = K*push_off
    c5 = M*R
    c6 = -1/M**2
    c7 = M*g
    c8 = -2*M
    c9 = -2*M*R
    c10 = -K*R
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
        w[16, k] = hip_torque * w[15, k]
        w[17, k] = -1 * w[5, k]  # -L2
        w[18, k] = w[17, k] + (L0 if k == 0 else 0.0)  # L0 - L2
        w[19, k] = R * w[10, k]  # R*cos(theta1)
        w[20, k] = _product(w, 5, 13, k)
        w[21, k] = w[19, k] + w[20, k]
        w[22, k] = _product(w, 3, 21, k)
        w[23, k] = _product(w, 1, 9, k)
        w[24, k] = R * w[23, k]  # L1*R*sin(theta1)
        w[25, k] = _product(w, 1, 5, k)
        w[26, k] = _product(w, 7, 9, k)
        w[27, k] = _product(w, 10, 6, k)
        w[28, k] = -1 * w[27, k]  # -sin(theta2)*cos(theta1)
        w[29, k] = w[26, k] + w[28, k]
        w[30, k] = _product(w, 25, 29, k)
        w[31, k] = _product(w, 5, 6, k)
        w[32, k] = c0 * w[31, k]  # -L2*R*sin(theta2)
        w[33, k] = w[24, k] + w[30, k] + w[32, k]
        w[34, k] = _product(w, 2, 33, k)
        w[35, k] = -1 * w[34, k]
        w[36, k] = w[22, k] + w[35, k]
        w[37, k] = w[5, k] + w[8, k]  # L2 + R*cos(theta2)
        w[38, k] = _quotient(w, 36, 37, 38, k)
        w[39, k] = _product(w, 18, 38, k)
        w[40, k] = _product(w, 39, 33, k)
        w[41, k] = damping * w[40, k]
        w[42, k] = w[16, k] + w[41, k]
        w[43, k] = _quotient(w, 42, 37, 43, k)
        w[44, k] = w[43, k] + (hip_torque if k == 0 else 0.0)
        w[45, k] = c1 * w[44, k]
        w[46, k] = hip_torque * w[29, k]
        w[47, k] = _product(w, 18, 21, k)
        w[48, k] = _product(w, 47, 38, k)
        w[49, k] = c2 * w[48, k]
        w[50, k] = w[46, k] + w[49, k]
        w[51, k] = _quotient(w, 50, 37, 51, k)
        w[52, k] = -1 * w[1, k]  # -L1
        w[53, k] = w[52, k] + (c3 if k == 0 else 0.0)  # L0 - L1 + push_off
        w[54, k] = _product(w, 3, 53, k)
        w[55, k] = c2 * w[54, k]  # -L1_dot*damping*(L0 - L1 + push_off)
        w[56, k] = w[51, k] + w[55, k] + (c4 if k == 0 else 0.0)
        w[57, k] = _product(w, 56, 9, k)
        w[58, k] = c5 * w[57, k]
        w[59, k] = w[45, k] + w[58, k]
        w[60, k] = c6 * w[59, k]
        w[61, k] = c7 * w[23, k]  # L1*M*g*sin(theta1)
        w[62, k] = _product(w, 3, 2, k)
        w[63, k] = _product(w, 62, 1, k)
        w[64, k] = c8 * w[63, k]  # -2*L1*L1_dot*M*theta1_dot
        w[65, k] = _product(w, 2, 2, k)  # theta1_dot**2
        w[66, k] = _product(w, 1, 65, k)
        w[67, k] = _product(w, 66, 9, k)
        w[68, k] = c5 * w[67, k]  # L1*M*R*theta1_dot**2*sin(theta1)
        w[69, k] = _product(w, 62, 10, k)
        w[70, k] = c9 * w[69, k]  # -2*L1_dot*M*R*theta1_dot*cos(theta1)
        w[71, k] = _product(w, 5, 5, k)  # L2**2
        w[72, k] = _product(w, 1, 71, k)
        w[73, k] = _product(w, 72, 29, k)
        w[74, k] = K * w[73, k]
        w[75, k] = _product(w, 71, 6, k)
        w[76, k] = c10 * w[75, k]  # -K*L2**2*R*sin(theta2)
        w[77, k] = c11 * w[31, k]  # K*L0*L2*R*sin(theta2)
        w[78, k] = _product(w, 25, 9, k)
        w[79, k] = c12 * w[78, k]  # K*L1*L2*R*sin(theta1)
        w[80, k] = c13 * w[23, k]  # -K*L0*L1*R*sin(theta1)
        w[81, k] = c14 * w[30, k]
        w[82, k] = w[74, k] + w[76, k] + w[77, k] + w[79, k] + w[80, k] + w[81, k]
        w[83, k] = _quotient(w, 82, 37, 83, k)
        w[84, k] = w[61, k] + w[64, k] + w[68, k] + w[70, k] + w[83, k]
        w[85, k] = c1 * w[84, k]
        w[86, k] = c15 * w[1, k]  # -K*L1
        w[87, k] = M * w[66, k]  # L1*M*theta1_dot**2
        w[88, k] = c16 * w[10, k]  # -M*g*cos(theta1)
        w[89, k] = _product(w, 71, 13, k)
        w[90, k] = c15 * w[89, k]
        w[91, k] = c11 * w[10, k]  # K*L0*R*cos(theta1)
        w[92, k] = c17 * w[20, k]
        w[93, k] = _product(w, 5, 10, k)
        w[94, k] = c10 * w[93, k]  # -K*L2*R*cos(theta1)
        w[95, k] = w[90, k] + w[91, k] + w[92, k] + w[94, k]
        w[96, k] = _quotient(w, 95, 37, 96, k)
        w[97, k] = w[86, k] + w[87, k] + w[88, k] + w[96, k] + (c17 if k == 0 else 0.0)
        w[98, k] = _product(w, 97, 9, k)
        w[99, k] = c5 * w[98, k]
        w[100, k] = w[85, k] + w[99, k]
        w[101, k] = c6 * w[100, k]
        w[102, k] = w[60, k] + w[101, k]
        w[103, k] = w[1, k] + w[19, k]  # L1 + R*cos(theta1)
        w[104, k] = _product(w, 103, 103, k)  # (L1 + R*cos(theta1))**2
        w[105, k] = _quotient(w, 102, 104, 105, k)
        w[106, k] = _product(w, 1, 1, k)  # L1**2
        w[107, k] = c1 * w[106, k]  # -L1**2*M
        w[108, k] = _product(w, 1, 10, k)
        w[109, k] = c9 * w[108, k]  # -2*L1*M*R*cos(theta1)
        w[110, k] = w[107, k] + w[109, k] + (c18 if k == 0 else 0.0)  # -L1**2*M - 2*L1*M*R*cos(theta1) - M*R**2
        w[111, k] = _product(w, 110, 56, k)
        w[112, k] = _product(w, 44, 9, k)
        w[113, k] = c5 * w[112, k]
        w[114, k] = w[111, k] + w[113, k]
        w[115, k] = c6 * w[114, k]
        w[116, k] = _product(w, 110, 97, k)
        w[117, k] = _product(w, 84, 9, k)
        w[118, k] = c5 * w[117, k]
        w[119, k] = w[116, k] + w[118, k]
        w[120, k] = c6 * w[119, k]
        w[121, k] = w[115, k] + w[120, k]
        w[122, k] = _quotient(w, 121, 104, 122, k)
        w[123, k] = _product(w, 3, 29, k)
        w[124, k] = _product(w, 2, 15, k)
        w[125, k] = w[123, k] + w[124, k]
        w[126, k] = _quotient(w, 125, 37, 126, k)
        # the state's next coefficient: x_{k+1} = f_k / (k + 1)
        w[0, k + 1] = w[2, k] / (k + 1)
        w[1, k + 1] = w[3, k] / (k + 1)
        w[2, k + 1] = w[105, k] / (k + 1)
        w[3, k + 1] = w[122, k] / (k + 1)
        w[4, k + 1] = w[126, k] / (k + 1)
        w[5, k + 1] = w[38, k] / (k + 1)


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_actuated_taylor_tangents(p, order, w, v, ncol, pcols, dq):
    """Tangents of double support with the damped, actuated leg's coefficients along ``ncol`` columns (after
    ``ds_actuated_taylor``, from v[0 .. 5, :ncol, 0] = Phi).

    Parameter-dependent constants: R, hip_torque, L0, c0, damping, c2, c3, c4, c5, c9, K, c10, c11, c12, c13, c14, c15, c17, c18.
    """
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
    c2 = -damping
    c3 = L0 + push_off
    c4 = K*push_off
    c5 = M*R
    c6 = -1/M**2
    c7 = M*g
    c8 = -2*M
    c9 = -2*M*R
    c10 = -K*R
    c11 = K*L0*R
    c12 = K*R
    c13 = -K*L0*R
    c14 = -K*L0
    c15 = -K
    c16 = -M*g
    c17 = K*L0
    c18 = -M*R**2
    # d(constant)/d(parameter) along each parameter column, zero along the state's
    for c in range(ncol):
        for i in range(19):
            dq[i, c] = 0.0
    for j in range(pcols.size):
        c = ncol - pcols.size + j
        column = pcols[j]
        if column == 0:  # R
            dq[0, c] = 1
            dq[2, c] = -1
            dq[3, c] = -1
            dq[6, c] = -1
            dq[8, c] = M
            dq[9, c] = -2*M
            dq[11, c] = -K
            dq[12, c] = -K*R + K*(H - R)
            dq[13, c] = K
            dq[14, c] = K*R - K*(H - R)
            dq[15, c] = K
            dq[17, c] = -K
            dq[18, c] = -2*M*R
        elif column == 1:  # K
            dq[7, c] = push_off
            dq[10, c] = 1
            dq[11, c] = -R
            dq[12, c] = R*(H - R)
            dq[13, c] = R
            dq[14, c] = -R*(H - R)
            dq[15, c] = -H + R
            dq[16, c] = -1
            dq[17, c] = H - R
        elif column == 4:  # damping
            dq[4, c] = 1
            dq[5, c] = -1
        elif column == 5:  # hip_torque
            dq[1, c] = 1
        elif column == 6:  # push_off
            dq[6, c] = 1
            dq[7, c] = K
    for c in range(ncol):
        for k in range(order):
            _tangent_sin_cos(w, v, 4, 6, 7, c, k)
            v[8, c, k] = R * v[7, c, k] + dq[0, c] * w[7, k]
            _tangent_sin_cos(w, v, 0, 9, 10, c, k)
            v[11, c, k] = _tangent_product(w, v, 10, 7, c, k)
            v[12, c, k] = _tangent_product(w, v, 9, 6, c, k)
            v[13, c, k] = v[11, c, k] + v[12, c, k]
            v[14, c, k] = _tangent_product(w, v, 1, 13, c, k)
            v[15, c, k] = v[8, c, k] + v[14, c, k]
            v[16, c, k] = hip_torque * v[15, c, k] + dq[1, c] * w[15, k]
            v[17, c, k] = -1 * v[5, c, k]
            v[18, c, k] = v[17, c, k] + (dq[2, c] if k == 0 else 0.0)
            v[19, c, k] = R * v[10, c, k] + dq[0, c] * w[10, k]
            v[20, c, k] = _tangent_product(w, v, 5, 13, c, k)
            v[21, c, k] = v[19, c, k] + v[20, c, k]
            v[22, c, k] = _tangent_product(w, v, 3, 21, c, k)
            v[23, c, k] = _tangent_product(w, v, 1, 9, c, k)
            v[24, c, k] = R * v[23, c, k] + dq[0, c] * w[23, k]
            v[25, c, k] = _tangent_product(w, v, 1, 5, c, k)
            v[26, c, k] = _tangent_product(w, v, 7, 9, c, k)
            v[27, c, k] = _tangent_product(w, v, 10, 6, c, k)
            v[28, c, k] = -1 * v[27, c, k]
            v[29, c, k] = v[26, c, k] + v[28, c, k]
            v[30, c, k] = _tangent_product(w, v, 25, 29, c, k)
            v[31, c, k] = _tangent_product(w, v, 5, 6, c, k)
            v[32, c, k] = c0 * v[31, c, k] + dq[3, c] * w[31, k]
            v[33, c, k] = v[24, c, k] + v[30, c, k] + v[32, c, k]
            v[34, c, k] = _tangent_product(w, v, 2, 33, c, k)
            v[35, c, k] = -1 * v[34, c, k]
            v[36, c, k] = v[22, c, k] + v[35, c, k]
            v[37, c, k] = v[5, c, k] + v[8, c, k]
            v[38, c, k] = _tangent_ratio(v[36, c, k], w, v, 37, 38, c, k)
            v[39, c, k] = _tangent_product(w, v, 18, 38, c, k)
            v[40, c, k] = _tangent_product(w, v, 39, 33, c, k)
            v[41, c, k] = damping * v[40, c, k] + dq[4, c] * w[40, k]
            v[42, c, k] = v[16, c, k] + v[41, c, k]
            v[43, c, k] = _tangent_ratio(v[42, c, k], w, v, 37, 43, c, k)
            v[44, c, k] = v[43, c, k] + (dq[1, c] if k == 0 else 0.0)
            v[45, c, k] = c1 * v[44, c, k]
            v[46, c, k] = hip_torque * v[29, c, k] + dq[1, c] * w[29, k]
            v[47, c, k] = _tangent_product(w, v, 18, 21, c, k)
            v[48, c, k] = _tangent_product(w, v, 47, 38, c, k)
            v[49, c, k] = c2 * v[48, c, k] + dq[5, c] * w[48, k]
            v[50, c, k] = v[46, c, k] + v[49, c, k]
            v[51, c, k] = _tangent_ratio(v[50, c, k], w, v, 37, 51, c, k)
            v[52, c, k] = -1 * v[1, c, k]
            v[53, c, k] = v[52, c, k] + (dq[6, c] if k == 0 else 0.0)
            v[54, c, k] = _tangent_product(w, v, 3, 53, c, k)
            v[55, c, k] = c2 * v[54, c, k] + dq[5, c] * w[54, k]
            v[56, c, k] = v[51, c, k] + v[55, c, k] + (dq[7, c] if k == 0 else 0.0)
            v[57, c, k] = _tangent_product(w, v, 56, 9, c, k)
            v[58, c, k] = c5 * v[57, c, k] + dq[8, c] * w[57, k]
            v[59, c, k] = v[45, c, k] + v[58, c, k]
            v[60, c, k] = c6 * v[59, c, k]
            v[61, c, k] = c7 * v[23, c, k]
            v[62, c, k] = _tangent_product(w, v, 3, 2, c, k)
            v[63, c, k] = _tangent_product(w, v, 62, 1, c, k)
            v[64, c, k] = c8 * v[63, c, k]
            v[65, c, k] = _tangent_product(w, v, 2, 2, c, k)
            v[66, c, k] = _tangent_product(w, v, 1, 65, c, k)
            v[67, c, k] = _tangent_product(w, v, 66, 9, c, k)
            v[68, c, k] = c5 * v[67, c, k] + dq[8, c] * w[67, k]
            v[69, c, k] = _tangent_product(w, v, 62, 10, c, k)
            v[70, c, k] = c9 * v[69, c, k] + dq[9, c] * w[69, k]
            v[71, c, k] = _tangent_product(w, v, 5, 5, c, k)
            v[72, c, k] = _tangent_product(w, v, 1, 71, c, k)
            v[73, c, k] = _tangent_product(w, v, 72, 29, c, k)
            v[74, c, k] = K * v[73, c, k] + dq[10, c] * w[73, k]
            v[75, c, k] = _tangent_product(w, v, 71, 6, c, k)
            v[76, c, k] = c10 * v[75, c, k] + dq[11, c] * w[75, k]
            v[77, c, k] = c11 * v[31, c, k] + dq[12, c] * w[31, k]
            v[78, c, k] = _tangent_product(w, v, 25, 9, c, k)
            v[79, c, k] = c12 * v[78, c, k] + dq[13, c] * w[78, k]
            v[80, c, k] = c13 * v[23, c, k] + dq[14, c] * w[23, k]
            v[81, c, k] = c14 * v[30, c, k] + dq[15, c] * w[30, k]
            v[82, c, k] = v[74, c, k] + v[76, c, k] + v[77, c, k] + v[79, c, k] + v[80, c, k] + v[81, c, k]
            v[83, c, k] = _tangent_ratio(v[82, c, k], w, v, 37, 83, c, k)
            v[84, c, k] = v[61, c, k] + v[64, c, k] + v[68, c, k] + v[70, c, k] + v[83, c, k]
            v[85, c, k] = c1 * v[84, c, k]
            v[86, c, k] = c15 * v[1, c, k] + dq[16, c] * w[1, k]
            v[87, c, k] = M * v[66, c, k]
            v[88, c, k] = c16 * v[10, c, k]
            v[89, c, k] = _tangent_product(w, v, 71, 13, c, k)
            v[90, c, k] = c15 * v[89, c, k] + dq[16, c] * w[89, k]
            v[91, c, k] = c11 * v[10, c, k] + dq[12, c] * w[10, k]
            v[92, c, k] = c17 * v[20, c, k] + dq[17, c] * w[20, k]
            v[93, c, k] = _tangent_product(w, v, 5, 10, c, k)
            v[94, c, k] = c10 * v[93, c, k] + dq[11, c] * w[93, k]
            v[95, c, k] = v[90, c, k] + v[91, c, k] + v[92, c, k] + v[94, c, k]
            v[96, c, k] = _tangent_ratio(v[95, c, k], w, v, 37, 96, c, k)
            v[97, c, k] = v[86, c, k] + v[87, c, k] + v[88, c, k] + v[96, c, k] + (dq[17, c] if k == 0 else 0.0)
            v[98, c, k] = _tangent_product(w, v, 97, 9, c, k)
            v[99, c, k] = c5 * v[98, c, k] + dq[8, c] * w[98, k]
            v[100, c, k] = v[85, c, k] + v[99, c, k]
            v[101, c, k] = c6 * v[100, c, k]
            v[102, c, k] = v[60, c, k] + v[101, c, k]
            v[103, c, k] = v[1, c, k] + v[19, c, k]
            v[104, c, k] = _tangent_product(w, v, 103, 103, c, k)
            v[105, c, k] = _tangent_ratio(v[102, c, k], w, v, 104, 105, c, k)
            v[106, c, k] = _tangent_product(w, v, 1, 1, c, k)
            v[107, c, k] = c1 * v[106, c, k]
            v[108, c, k] = _tangent_product(w, v, 1, 10, c, k)
            v[109, c, k] = c9 * v[108, c, k] + dq[9, c] * w[108, k]
            v[110, c, k] = v[107, c, k] + v[109, c, k] + (dq[18, c] if k == 0 else 0.0)
            v[111, c, k] = _tangent_product(w, v, 110, 56, c, k)
            v[112, c, k] = _tangent_product(w, v, 44, 9, c, k)
            v[113, c, k] = c5 * v[112, c, k] + dq[8, c] * w[112, k]
            v[114, c, k] = v[111, c, k] + v[113, c, k]
            v[115, c, k] = c6 * v[114, c, k]
            v[116, c, k] = _tangent_product(w, v, 110, 97, c, k)
            v[117, c, k] = _tangent_product(w, v, 84, 9, c, k)
            v[118, c, k] = c5 * v[117, c, k] + dq[8, c] * w[117, k]
            v[119, c, k] = v[116, c, k] + v[118, c, k]
            v[120, c, k] = c6 * v[119, c, k]
            v[121, c, k] = v[115, c, k] + v[120, c, k]
            v[122, c, k] = _tangent_ratio(v[121, c, k], w, v, 104, 122, c, k)
            v[123, c, k] = _tangent_product(w, v, 3, 29, c, k)
            v[124, c, k] = _tangent_product(w, v, 2, 15, c, k)
            v[125, c, k] = v[123, c, k] + v[124, c, k]
            v[126, c, k] = _tangent_ratio(v[125, c, k], w, v, 37, 126, c, k)
            v[0, c, k + 1] = v[2, c, k] / (k + 1)
            v[1, c, k + 1] = v[3, c, k] / (k + 1)
            v[2, c, k + 1] = v[105, c, k] / (k + 1)
            v[3, c, k + 1] = v[122, c, k] / (k + 1)
            v[4, c, k + 1] = v[126, c, k] / (k + 1)
            v[5, c, k + 1] = v[38, c, k] / (k + 1)


@njit(cache=True, error_model="numpy", _nrt=False)
def ss_taylor_guards(t0, p, order, w, gw):
    """Coefficients 0 .. order of the single support guards along the step from time
    ``t0`` (s) into ``gw``, after the phase's coefficients.

    Derived by: derive.kernels.single_support_events, with Theta_td = Theta - omega t.
    """
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    L0 = H - R  # m
    c0 = -omega
    c1 = -L0
    # the time t0 + h
    w[127, 0] = t0
    w[127, 1] = 1.0
    for k in range(2, order + 1):
        w[127, k] = 0.0
    for k in range(order + 1):
        _sin_cos(w, 0, 128, 129, k)  # cos(theta)
        w[130, k] = _product(w, 1, 129, k)
        w[131, k] = c0 * w[127, k]  # -omega*t
        w[132, k] = w[131, k] + (Theta if k == 0 else 0.0)  # Theta - omega*t
        _sin_cos_linear(w, 132, 133, 134, k)  # cos(Theta - omega*t)
        w[135, k] = c1 * w[134, k]  # -L0*cos(Theta - omega*t)
        w[136, k] = w[130, k] + w[135, k]  # L*cos(theta) - L0*cos(Theta - omega*t)
        w[137, k] = w[1, k] + (c1 if k == 0 else 0.0)  # L - L0
        gw[0, k] = w[136, k]
        gw[1, k] = w[137, k]
        gw[2, k] = w[0, k]
        gw[3, k] = w[2, k]
        gw[4, k] = w[130, k]


@njit(cache=True, error_model="numpy", _nrt=False)
def ds_taylor_guards(t0, p, order, w, gw):
    """Coefficients 0 .. order of the double support guards along the step from time
    ``t0`` (s) into ``gw``, after the phase's coefficients.

    Derived by: derive.kernels.double_support_events, with Theta_td = Theta - omega t.
    """
    H = p[2]
    R = p[3]
    push_off = p[9]
    L0 = H - R  # m
    c0 = -L0 - push_off
    c1 = -L0
    # the time t0 + h
    w[127, 0] = t0
    w[127, 1] = 1.0
    for k in range(2, order + 1):
        w[127, k] = 0.0
    for k in range(order + 1):
        w[128, k] = w[1, k] + (c0 if k == 0 else 0.0)  # -L0 + L1 - push_off
        w[129, k] = w[5, k] + (c1 if k == 0 else 0.0)  # -L0 + L2
        _sin_cos(w, 0, 130, 131, k)  # cos(theta1)
        w[132, k] = _product(w, 1, 131, k)
        gw[0, k] = w[128, k]
        gw[1, k] = w[129, k]
        gw[2, k] = w[2, k]
        gw[3, k] = w[132, k]


@njit(cache=True, error_model="numpy", _nrt=False)
def fl_taylor_guards(t0, p, order, w, gw):
    """Coefficients 0 .. order of the flight guards along the step from time
    ``t0`` (s) into ``gw``, after the phase's coefficients.

    Derived by: derive.kernels.flight_events, with Theta_td = Theta - omega t.
    """
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    L0 = H - R  # m
    c0 = -omega
    c1 = -L0
    c2 = -R
    # the time t0 + h
    w[127, 0] = t0
    w[127, 1] = 1.0
    for k in range(2, order + 1):
        w[127, k] = 0.0
    for k in range(order + 1):
        w[128, k] = c0 * w[127, k]  # -omega*t
        w[129, k] = w[128, k] + (Theta if k == 0 else 0.0)  # Theta - omega*t
        _sin_cos_linear(w, 129, 130, 131, k)  # cos(Theta - omega*t)
        w[132, k] = c1 * w[131, k]  # -L0*cos(Theta - omega*t)
        w[133, k] = w[1, k] + w[132, k] + (c2 if k == 0 else 0.0)  # -L0*cos(Theta - omega*t) - R + y
        w[134, k] = w[1, k] + (c2 if k == 0 else 0.0)  # -R + y
        gw[0, k] = w[133, k]
        gw[1, k] = w[134, k]
