# Generated from templates/kernels.py.jinja by `python -m derive generate`.
# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is stale.
# sympy 1.14.0, jinja2 3.1.6; symbolic inputs sha256 bf6dd418da4bf421
"""Per-limb outputs: mass position and velocity, ground reaction, centre of pressure, roller centre.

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
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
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
def limb_outputs_jacobian(x, p, out):
    """Jacobian of limb_outputs with respect to the state.

    Implements: A.2, B.1-B.5 (reaction along COP -> mass, axial part K (L0 - L)), differentiated.
    Derived by: derive.kernels.limb_outputs, differentiated (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: shape (7, 4)
    Total ops: 53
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
    w0 = L*cos_theta
    w1 = R + w0
    w2 = L*sin_theta
    w3 = -w2
    w4 = -L + L0
    w5 = L + R*cos_theta
    w6 = 1/w5
    w7 = K*w6
    w8 = w4*w7
    w9 = w5**(-2)
    w10 = K*w4*w9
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
    out[4, 0] = L*R*sin_theta**2*w10 + w0*w8
    out[4, 1] = K*sin_theta*w4*w6 - w10*w2 - w2*w7
    out[4, 2] = 0
    out[4, 3] = 0
    out[5, 0] = K*R*sin_theta*w1*w4*w9 - w2*w8
    out[5, 1] = K*cos_theta*w4*w6 - w1*w10 - w1*w7
    out[5, 2] = 0
    out[5, 3] = 0
    out[6, 0] = R
    out[6, 1] = 0
    out[6, 2] = 0
    out[6, 3] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def limb_outputs_parameter_jacobian(x, p, out):
    """Jacobian of limb_outputs with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.kernels.limb_outputs, differentiated in the parameters (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    out: shape (7, 7), column = layout SENS_*
    Total ops: 29
    """
    # inputs
    theta = x[0]
    L = x[1]
    theta_dot = x[2]
    H = p[2]
    R = p[3]
    K = p[4]
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = L + R*cos_theta
    w1 = 1/w0
    w2 = K*w1
    w3 = L*sin_theta
    w4 = L*cos_theta
    w5 = H - L - R
    w6 = K*w5/w0**2
    w7 = w1*w5
    w8 = R + w4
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
    out[4, 0] = -sin_theta*w4*w6 - w2*w3
    out[4, 1] = w3*w7
    out[4, 2] = 0
    out[4, 3] = 0
    out[4, 4] = 0
    out[4, 5] = 0
    out[4, 6] = 0
    out[5, 0] = K*w1*w5 - cos_theta*w6*w8 - w2*w8
    out[5, 1] = w7*w8
    out[5, 2] = 0
    out[5, 3] = 0
    out[5, 4] = 0
    out[5, 5] = 0
    out[5, 6] = 0
    out[6, 0] = theta
    out[6, 1] = 0
    out[6, 2] = 0
    out[6, 3] = 0
    out[6, 4] = 0
    out[6, 5] = 0
    out[6, 6] = 0


@njit(cache=True, error_model="numpy", _nrt=False)
def limb_actuation_outputs(x, p, rest_offset, out):
    """What the damped, actuated leg adds to limb_outputs (its ground reaction).

    Implements: F . dr/dq = Q (virtual work of the limb, derive/actuation.py).
    Derived by: derive.actuation.limb_force (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    rest_offset: the limb's rest length less L0 (push-off in double support) (m)
    out: shape (7,), added to (fx, fy)
    Total ops: 31
    """
    # inputs
    theta = x[0]
    L = x[1]
    L_dot = x[3]
    H = p[2]
    R = p[3]
    K = p[4]
    damping = p[7]
    hip_torque = p[8]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = 1/(L + R*cos_theta)
    w1 = K*rest_offset
    w2 = L_dot*damping
    w3 = sin_theta*w2
    w4 = L*w3
    # outputs
    out[4] += w0*(L**2*w3 + L*sin_theta*w1 - L0*w4 + cos_theta*hip_torque - rest_offset*w4)
    out[5] += w0*(-hip_torque*sin_theta + (w1 - w2*(-L + L0 + rest_offset))*(L*cos_theta + R))


@njit(cache=True, error_model="numpy", _nrt=False)
def limb_actuation_outputs_jacobian(x, p, rest_offset, out):
    """Jacobian of limb_actuation_outputs with respect to the state.

    Implements: F . dr/dq = Q (virtual work of the limb, derive/actuation.py), differentiated.
    Derived by: derive.actuation.limb_force, differentiated (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    rest_offset: the limb's rest length less L0 (push-off in double support) (m)
    out: shape (7, 4), added to
    Total ops: 84
    """
    # inputs
    theta = x[0]
    L = x[1]
    L_dot = x[3]
    H = p[2]
    R = p[3]
    K = p[4]
    damping = p[7]
    hip_torque = p[8]
    L0 = H - R  # spring slack length (m)
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = L + R*cos_theta
    w1 = 1/w0
    w2 = hip_torque*sin_theta
    w3 = L*cos_theta
    w4 = L_dot*damping
    w5 = w3*w4
    w6 = L**2
    w7 = w0**(-2)
    w8 = cos_theta*hip_torque
    w9 = K*rest_offset
    w10 = sin_theta*w9
    w11 = L*sin_theta
    w12 = w11*w4
    w13 = w7*(L*w10 - L0*w12 + L_dot*damping*sin_theta*w6 - rest_offset*w12 + w8)
    w14 = R*sin_theta
    w15 = sin_theta*w4
    w16 = damping*w11
    w17 = -L + L0 + rest_offset
    w18 = -w17*w4 + w9
    w19 = R + w3
    w20 = w7*(w18*w19 - w2)
    # outputs
    out[4, 0] += w1*(K*L*cos_theta*rest_offset - L0*w5 + L_dot*cos_theta*damping*w6 - rest_offset*w5 - w2) + w13*w14
    out[4, 1] += w1*(-L0*w15 - rest_offset*w15 + w10 + 2*w12) - w13
    out[4, 3] += w1*(-L0*w16 + damping*sin_theta*w6 - rest_offset*w16)
    out[5, 0] += w1*(-w11*w18 - w8) + w14*w20
    out[5, 1] += w1*(cos_theta*w18 + w19*w4) - w20
    out[5, 3] += -damping*w1*w17*w19


@njit(cache=True, error_model="numpy", _nrt=False)
def limb_actuation_outputs_parameter_jacobian(x, p, rest_offset, out):
    """Jacobian of limb_actuation_outputs with respect to the parameters R, K, Theta, omega.

    Implements: parameter sensitivities (the fit's exact gradient).
    Derived by: derive.actuation.limb_force, differentiated in the parameters (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    rest_offset: the limb's rest length less L0 (push-off in double support) (m)
    out: shape (7, 7), column = layout SENS_*, added to
    Total ops: 59
    """
    # inputs
    theta = x[0]
    L = x[1]
    L_dot = x[3]
    H = p[2]
    R = p[3]
    K = p[4]
    damping = p[7]
    hip_torque = p[8]
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = L + R*cos_theta
    w1 = 1/w0
    w2 = sin_theta*w1
    w3 = L_dot*damping
    w4 = K*rest_offset
    w5 = L**2
    w6 = L_dot*sin_theta
    w7 = L*rest_offset
    w8 = w6*w7
    w9 = H - R
    w10 = L*w6*w9
    w11 = cos_theta/w0**2
    w12 = L*cos_theta + R
    w13 = -L + rest_offset + w9
    w14 = -w13*w3 + w4
    w15 = w1*w12
    # outputs
    out[4, 0] += L*w2*w3 - w11*(L*sin_theta*w4 + cos_theta*hip_torque - damping*w10 + damping*w5*w6 - damping*w8)
    out[4, 1] += w2*w7
    out[4, 4] += w1*(L_dot*sin_theta*w5 - w10 - w8)
    out[4, 5] += cos_theta*w1
    out[5, 0] += w1*(w12*w3 + w14) - w11*(-hip_torque*sin_theta + w12*w14)
    out[5, 1] += rest_offset*w15
    out[5, 4] += -L_dot*w13*w15
    out[5, 5] += -w2


@njit(cache=True, error_model="numpy", _nrt=False)
def limb_trailing_offset_parameter_jacobian(x, p, rest_offset, out):
    """What the trailing limb's rest-length offset (the push-off dL in double support) adds to the push-off column of limb_actuation_outputs_parameter_jacobian.

    Implements: the same, differentiated in rest_offset = dL.
    Derived by: derive.kernels.limb_trailing_offset_parameter_jacobian (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    rest_offset: the limb's rest length less L0 (push-off in double support) (m)
    out: shape (7, 7), column = layout SENS_*, added to
    Total ops: 16
    """
    # inputs
    theta = x[0]
    L = x[1]
    L_dot = x[3]
    R = p[3]
    K = p[4]
    damping = p[7]
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    w0 = 1/(L + R*cos_theta)
    w1 = L*sin_theta
    w2 = L_dot*damping
    # outputs
    out[4, 6] += w0*(K*w1 - w1*w2)
    out[5, 6] += w0*(K - w2)*(L*cos_theta + R)


@njit(cache=True, error_model="numpy", _nrt=False)
def limb_roller_centre(x, out):
    """A limb's roller centre less the mass position, on the ground or off it.

    Implements: A.2 (mass = roller centre + L (sin theta, cos theta), docs/conventions.md).
    Derived by: derive.kernels.roller_centre_offset (docs/equations.md).
    x: 0: theta (rad), 1: L (m), 2: theta_dot (rad/s), 3: L_dot (m/s)
    out: shape (2,): x, y of the roller centre less the mass's (m)
    Total ops: 6
    """
    # inputs
    theta = x[0]
    L = x[1]
    # intermediate terms
    sin_theta = sin(theta)
    cos_theta = cos(theta)
    # outputs
    out[0] = -L*sin_theta
    out[1] = -L*cos_theta


@njit(cache=True, error_model="numpy", _nrt=False)
def swing_limb_state(p, t, out):
    """State of the massless swing limb at time t, off the ground.

    Implements: docs/conventions.md, half cycle step 1 (theta2 = -(Theta - omega t), L2 = L0).
    Derived by: derive.kernels.swing_limb_state (docs/equations.md).
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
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
    Derived by: derive.kernels.slack_length (docs/equations.md).
    p: 0: M (kg), 1: g (m/s^2), 2: H (m), 3: R (m), 4: K (N/m), 5: Theta (rad), 6: omega (rad/s), 7: damping (N s/m^2), 8: hip_torque (N m), 9: push_off (m)
    returns: L0 (m)
    Total ops: 0
    """
    # inputs
    H = p[2]
    R = p[3]
    L0 = H - R  # spring slack length (m)
    # outputs
    return L0
