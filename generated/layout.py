# Generated from templates/layout.py.jinja by `python -m derive generate`.
# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is stale.
# sympy 1.14.0, jinja2 3.1.6; symbolic inputs sha256 def591df92ff5612
"""Index constants, units and defaults of the flat arrays, from derive/layout.py."""

# parameters p[...]
P_M = 0  # M (kg): point mass (whole-body centre of mass)
P_G = 1  # g (m/s^2): gravitational acceleration
P_H = 2  # H (m): height of the mass upright and unstretched; L0 = H - R
P_R = 3  # R (m): roller-foot radius
P_K = 4  # K (N/m): limb stiffness
P_THETA = 5  # Theta (rad): limb impact angle (from vertical)
N_PARAMS = 6
PARAM_NAMES = ("M", "g", "H", "R", "K", "Theta", )
PARAM_UNITS = ("kg", "m/s^2", "m", "m", "N/m", "rad", )
PARAM_DEFAULTS = (80.0, 9.81, 1.0, 0.3, 22000.0, 0.4406956361285682, )

# single-support state x[...] (the stance limb)
SS_THETA = 0  # theta (rad): stance limb angle from vertical, + when mass ahead
SS_L = 1  # L (m): stance spring length
SS_THETA_DOT = 2  # theta_dot (rad/s): stance limb angular velocity
SS_L_DOT = 3  # L_dot (m/s): stance spring lengthening rate
N_SS = 4

# double-support state x[...]
DS_THETA1 = 0  # theta1 (rad): trailing limb angle
DS_L1 = 1  # L1 (m): trailing spring length
DS_THETA1_DOT = 2  # theta1_dot (rad/s): trailing limb angular velocity
DS_L1_DOT = 3  # L1_dot (m/s): trailing spring lengthening rate
DS_THETA2 = 4  # theta2 (rad): leading limb angle
DS_L2 = 5  # L2 (m): leading spring length
N_DS = 6

# single-support guards (index into ss_events), direction +1 rising / -1 falling
SS_EV_TOUCHDOWN = 0  # swing roller reaches the ground: L cos(theta) - L0 cos(Theta) falls to 0
SS_EV_TAKEOFF = 1  # stance spring reaches slack length L0 before the step is done
SS_EV_UPRIGHT = 2  # stance limb passes the vertical: theta rises to 0
SS_EV_FALLING_BACKWARD = 3  # stance limb angular velocity falls to 0
SS_EV_BOTTOM_OUT = 4  # mass reaches roller-centre height: L cos(theta) falls to 0
N_SS_EVENTS = 5
SS_EVENT_NAMES = ("touchdown", "takeoff", "upright", "falling_backward", "bottom_out", )
SS_EVENT_DIRECTIONS = (-1, 1, 1, -1, -1, )

# double-support guards (index into ds_events)
DS_EV_LIFTOFF = 0  # trailing spring reaches slack length: L1 - L0 rises to 0
DS_EV_LEADING_UNLOAD = 1  # leading spring reaches slack length first: L2 - L0 rises to 0
DS_EV_FALLING_BACKWARD = 2  # trailing limb angular velocity falls to 0
DS_EV_BOTTOM_OUT = 3  # mass reaches roller-centre height: L1 cos(theta1) falls to 0
N_DS_EVENTS = 4
DS_EVENT_NAMES = ("liftoff", "leading_unload", "falling_backward", "bottom_out", )
DS_EVENT_DIRECTIONS = (1, 1, -1, -1, )
