# Generated from templates/kernels.py.jinja by `python -m derive generate`.
# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is stale.
# sympy 1.14.0, jinja2 3.1.6; symbolic inputs sha256 6d188d65be9313c0
"""Per-limb outputs: mass position and velocity, ground reaction, centre of pressure.

Each kernel reads flat float64 arrays (state ``x``, parameters ``p``, unknowns ``u``; index
constants in ``layout``; symbols and signs in docs/conventions.md) and either writes its
result into ``out`` or returns a float.  Kernels allocate
nothing, so they are compiled without numba's reference counting (``_nrt=False``).
"""

from math import cos, sin

from numba import njit


@njit(cache=True, error_model="numpy", _nrt=False)
def limb_outputs(x, p, out):
    """Mass kinematics, ground reaction and COP through one limb in contact.

    Implements: A.2, B.1-B.5 (reaction along COP -> mass, axial part K (L0 - L)).
    Derived by: derive.kernels.limb_outputs (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s)
    out: shape (7,): x (m), y (m), x_dot (m/s), y_dot (m/s), fx (N), fy (N), x_cop (m)
    Total ops: 22
    """
    # inputs
    theta = x[0]
    L = x[1]
    theta_dot = x[2]
    L_dot = x[3]
    H = p[2]
    R = p[3]
    K = p[4]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = L*sin_theta
    w1 = R*theta
    w2 = L*cos_theta
    w3 = R + w2
    w4 = K*(-L + L0)/(L + R*cos_theta)
    # outputs
    out[0] = w0 + w1
    out[1] = w3
    out[2] = L_dot*sin_theta + R*theta_dot + theta_dot*w2
    out[3] = L_dot*cos_theta - theta_dot*w0
    out[4] = w0*w4
    out[5] = w3*w4
    out[6] = w1


@njit(cache=True, error_model="numpy", _nrt=False)
def swing_limb_state(p, t, out):
    """State of the massless swing limb at time t, off the ground.

    Implements: docs/conventions.md, half cycle step 1 (theta2 = -(Theta - omega t), L2 = L0).
    Derived by: derive.kernels.swing_limb_state (docs/equations.md).
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s)
    t: time from the upright start of the half cycle (s)
    out: limb state, shape (4,)
    Total ops: 1
    """
    # inputs
    H = p[2]
    R = p[3]
    Theta = p[5]
    omega = p[6]
    L0 = H - R  # spring slack length (m)
    Theta_td = Theta - omega*t  # swing-limb angle at time t (rad)
    # outputs
    out[0] = -Theta_td
    out[1] = L0
    out[2] = omega
    out[3] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def slack_length(p):
    """Spring slack length L0 (m).

    Implements: docs/conventions.md symbols (L0 from H and R).
    Derived by: derive.symbols.L0 (docs/equations.md).
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s)
    returns: L0 (m)
    Total ops: 0
    """
    # inputs
    H = p[2]
    R = p[3]
    L0 = H - R  # spring slack length (m)
    # outputs
    return L0
