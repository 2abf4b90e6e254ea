# Generated from templates/layout.py.jinja by `python -m derive generate`.
# Do NOT edit by hand: `make derive` rewrites it and `make check` fails when it is stale.
# sympy 1.14.0, jinja2 3.1.6; symbolic inputs sha256 c0d57b038f876f25
"""Index constants, units and defaults of the flat arrays, from derive/layout.py."""

# parameters p[...]
P_M = 0  # M (kg): point mass (whole-body centre of mass)
P_G = 1  # g (m/s^2): gravitational acceleration
P_H = 2  # H (m): height of the mass upright and unstretched; L0 = H - R
P_R = 3  # R (m): roller-foot radius
P_K = 4  # K (N/m): limb stiffness
P_THETA = 5  # Theta (rad): limb impact angle (from vertical)
P_OMEGA = 6  # omega (rad/s): swing-leg retraction rate: the swing limb's angle is Theta - omega t (variants.py)
P_DAMPING = 7  # damping (N s/m^2): leg damping b: axial damper force -b (L0 - L) dL/dt on each stance limb (variants.py)
P_HIP_TORQUE = 8  # hip_torque (N m): constant torque tau on each stance limb's angle theta, + forward (variants.py)
P_PUSH_OFF = 9  # push_off (m): push-off dL: the trailing limb's rest length is L0 + dL in double support (variants.py)
N_PARAMS = 10

PARAM_NAMES = ("M", "g", "H", "R", "K", "Theta", "omega", "damping", "hip_torque", "push_off", )
PARAM_UNITS = ("kg", "m/s^2", "m", "m", "N/m", "rad", "rad/s", "N s/m^2", "N m", "m", )
PARAM_DEFAULTS = (80.0, 9.81, 1.0, 0.3, 22000.0, 0.4406956361285682, 0.0, 0.0, 0.0, 0.0, )
#: as users give them: ModelParameters field (CLI option, explorer key), label, symbol, unit, default
PARAM_FIELDS = ("mass", "gravity", "height", "radius", "stiffness", "angle", "retraction", "damping", "hip_torque", "push_off", )
PARAM_LABELS = ("mass", "gravity", "height", "roller radius", "stiffness", "impact angle", "retraction", "leg damping", "hip torque", "push-off", )
PARAM_SYMBOLS = ("M", "g", "H", "R", "K", "Theta", "omega", "b", "tau", "dL", )
PARAM_SHOWN_UNITS = ("kg", "m/s^2", "m", "m", "N/m", "deg", "rad/s", "N s/m^2", "N m", "m", )
PARAM_SHOWN_DEFAULTS = (80.0, 9.81, 1.0, 0.3, 22000.0, 25.25, 0.0, 0.0, 0.0, 0.0, )
PARAM_MEANINGS = (
    "point mass (whole-body centre of mass)",
    "gravitational acceleration",
    "height of the mass upright and unstretched; L0 = H - R",
    "roller-foot radius",
    "limb stiffness",
    "limb impact angle (from vertical)",
    "swing-leg retraction rate: the swing limb's angle is Theta - omega t (variants.py)",
    "leg damping b: axial damper force -b (L0 - L) dL/dt on each stance limb (variants.py)",
    "constant torque tau on each stance limb's angle theta, + forward (variants.py)",
    "push-off dL: the trailing limb's rest length is L0 + dL in double support (variants.py)",
)
#: the model's domain in the shown unit (None: unbounded) and whether each bound is allowed
PARAM_LOW = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, None, None, )
PARAM_HIGH = (None, None, None, None, None, 90.0, None, None, None, None, )
PARAM_LOW_CLOSED = (False, False, False, True, False, False, True, True, False, False, )
PARAM_HIGH_CLOSED = (False, False, False, False, False, False, False, False, False, False, )

# parameter-sensitivity columns of the *_parameter_* kernels
SENS_R = 0  # R (m): roller-foot radius
SENS_K = 1  # K (N/m): limb stiffness
SENS_THETA = 2  # Theta (rad): limb impact angle (from vertical)
SENS_OMEGA = 3  # omega (rad/s): swing-leg retraction rate: the swing limb's angle is Theta - omega t (variants.py)
SENS_DAMPING = 4  # damping (N s/m^2): leg damping b: axial damper force -b (L0 - L) dL/dt on each stance limb (variants.py)
SENS_HIP_TORQUE = 5  # hip_torque (N m): constant torque tau on each stance limb's angle theta, + forward (variants.py)
SENS_PUSH_OFF = 6  # push_off (m): push-off dL: the trailing limb's rest length is L0 + dL in double support (variants.py)
N_SENS = 7

#: p index of each sensitivity column
SENS_PARAMETER_INDEX = (P_R, P_K, P_THETA, P_OMEGA, P_DAMPING, P_HIP_TORQUE, P_PUSH_OFF, )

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
SS_EV_TOUCHDOWN = 0  # swing roller reaches the ground: L cos(theta) - L0 cos(Theta - omega t) falls to 0
SS_EV_TAKEOFF = 1  # stance spring reaches slack length L0 before the step is done
SS_EV_UPRIGHT = 2  # stance limb passes the vertical: theta rises to 0
SS_EV_FALLING_BACKWARD = 3  # stance limb angular velocity falls to 0
SS_EV_BOTTOM_OUT = 4  # mass reaches roller-centre height: L cos(theta) falls to 0
N_SS_EVENTS = 5
SS_EVENT_NAMES = ("touchdown", "takeoff", "upright", "falling_backward", "bottom_out", )
SS_EVENT_DIRECTIONS = (-1, 1, 1, -1, -1, )
#: outcome code each guard reports when it ends a phase that it does not complete (0 = goal)
SS_EVENT_OUTCOMES = (0, 1, 0, 2, 3, )


# double-support guards (index into ds_events), direction +1 rising / -1 falling
DS_EV_LIFTOFF = 0  # trailing spring reaches its rest length (slack, plus any push-off): L1 - L0 - dL rises to 0
DS_EV_LEADING_UNLOAD = 1  # leading spring reaches slack length first: L2 - L0 rises to 0
DS_EV_FALLING_BACKWARD = 2  # trailing limb angular velocity falls to 0
DS_EV_BOTTOM_OUT = 3  # mass reaches roller-centre height: L1 cos(theta1) falls to 0
N_DS_EVENTS = 4
DS_EVENT_NAMES = ("liftoff", "leading_unload", "falling_backward", "bottom_out", )
DS_EVENT_DIRECTIONS = (1, 1, -1, -1, )
#: outcome code each guard reports when it ends a phase that it does not complete (0 = goal)
DS_EVENT_OUTCOMES = (0, 4, 2, 3, )


# flight state x[...] (the mass, from the take-off roller's origin)
FL_X = 0  # x (m): mass x from the take-off limb's roller origin c
FL_Y = 1  # y (m): mass height
FL_X_DOT = 2  # x_dot (m/s): mass forward velocity
FL_Y_DOT = 3  # y_dot (m/s): mass vertical velocity
N_FL = 4


# flight guards (index into fl_events), direction +1 rising / -1 falling
FL_EV_TOUCHDOWN = 0  # swing roller reaches the ground: y - R - L0 cos(Theta - omega t) falls to 0
FL_EV_BOTTOM_OUT = 1  # mass reaches roller-centre height before the swing roller touched down: y - R falls to 0
N_FL_EVENTS = 2
FL_EVENT_NAMES = ("touchdown", "bottom_out", )
FL_EVENT_DIRECTIONS = (-1, -1, )
#: outcome code each guard reports when it ends a phase that it does not complete (0 = goal)
FL_EVENT_OUTCOMES = (0, 3, )


# model variants (derive/variants.py): each adds parameters; at their defaults it is the first
VARIANT_NAMES = ("fixed_leg", "retraction", "damped_actuated", )
VARIANT_PARAMETERS = ((), (P_OMEGA, ), (P_DAMPING, P_HIP_TORQUE, P_PUSH_OFF, ), )

# phases of a half cycle
PHASE_SS1 = 0  # single support (limb 1) (single)
PHASE_DS = 1  # double support (double)
PHASE_SS2 = 2  # single support (limb 2) (single)
PHASE_FL = 3  # flight (flight)
N_PHASES = 4
PHASE_NAMES = ("single support (limb 1)", "double support", "single support (limb 2)", "flight", )
PHASE_SUPPORT = ("single", "double", "single", "flight", )
PHASE_STATE_SIZE = (4, 6, 4, 4, )

# integrators of a phase (records.Tolerances.method)
INTEGRATOR_DOP853 = 0  # adaptive Dormand-Prince 8(5,3) with dense output (core/integrator.py)
INTEGRATOR_TAYLOR = 1  # Taylor series of the generated recurrences, Jorba & Zou's steps (core/taylor.py)
INTEGRATOR_NAMES = ("dop853", "taylor", )

# gait kinds: the transitions of each, (phase, event index, next phase or -1 for the end)
GAIT_WALK = 0  # walking: single support, double support, single support (the paper's half cycle)
GAIT_RUN = 1  # running: single support, take-off into flight, touchdown, single support
N_GAITS = 2
GAIT_NAMES = ("walk", "run", )
GAIT_TRANSITIONS = (
    ((0, 0, 1), (1, 0, 2), (2, 2, -1), ),
    ((0, 1, 3), (3, 0, 2), (2, 2, -1), ),
)
#: per gait, per start margin (MARGIN_*): whether an upright start must satisfy it
GAIT_START_MARGINS = (
    (True, True, True, ),
    (True, True, False, ),
)

# outcomes of a simulation (codes of rollerwalk's Outcome)
OUT_OK = 0
OUT_TAKEOFF = 1
OUT_FALLING_BACKWARD = 2
OUT_BOTTOM_OUT = 3
OUT_LEADING_UNLOAD = 4
OUT_TIME_LIMIT = 5
OUT_INTEGRATION_FAILURE = 6
OUT_INVALID_START = 7
OUT_NOT_CONVERGED = 8
OUT_STEP_LIMIT = 9
N_OUTCOMES = 10
OUTCOME_NAMES = ("ok", "takeoff", "falling_backward", "bottom_out", "leading_unload", "time_limit", "integration_failure", "invalid_start", "not_converged", "step_limit", )
OUTCOME_MESSAGES = (
    "half cycle completed",
    "take-off in single support: the stance spring reached its slack length before the step was done",
    "falling backward: the stance limb's angular velocity reached zero before the half cycle ended",
    "bottoming out: the mass reached roller-centre height",
    "leading limb unloaded in double support: its spring reached slack length before the trailing one",
    "no event before the time limit",
    "integration failed (step size underflow or non-finite state)",
    "invalid start: the stance spring must be compressed (0 < L < L0) and the swing roller above the ground (L cos(theta) > L0 cos(Theta))",
    "no periodic gait: the shooter's residual stalled above tolerance from every start",
    "work limit: the integration took more steps than any gait needs (per phase or per solve); the input is far outside walking and running",
)

# start margins out[...] (ss_start_margins)
MARGIN_COMPRESSED = 0  # compressed (m): L > 0: the spring has not collapsed
MARGIN_BELOW_SLACK = 1  # below_slack (m): L0 - L > 0: the spring is compressed
MARGIN_SWING_CLEARANCE = 2  # swing_clearance (m): L cos(theta) - L0 cos(Theta) > 0: swing roller above ground
N_START_MARGINS = 3


# shooter unknowns u[...] (the upright start of limb 1)
U_L = 0  # L (m): stance spring length at the upright start
U_THETA_DOT = 1  # theta_dot (rad/s): stance limb angular velocity at the upright start
N_UNKNOWNS = 2


# shooter residual r[...]
RES_L = 0  # L (m): L2(tf) - L1(0)
RES_THETA_DOT = 1  # theta_dot (rad/s): theta2_dot(tf) - theta1_dot(0)
RES_L_DOT = 2  # L_dot (m/s): L2_dot(tf) (the apex of the next half cycle)
RES_SPEED = 3  # speed (m/s): step length / tf - v
N_RESIDUALS = 4


# half-cycle summary[...]
SUM_T_TOUCHDOWN = 0  # t_touchdown (s): touchdown of limb 2
SUM_T_LIFTOFF = 1  # t_liftoff (s): limb 1 leaves the ground (lift-off ending double support, or take-off into flight)
SUM_T_FINAL = 2  # t_final (s): limb 2 upright: the half period tf
SUM_STEP_LENGTH = 3  # step_length (m): c2 - c1, fixed at limb 2's touchdown
SUM_RHS_EVALUATIONS = 4  # rhs_evaluations (1): right-hand-side evaluations
SUM_THETA1_LIFTOFF = 5  # theta1_liftoff (rad): limb 1 angle when it leaves the ground
N_SUMMARY = 6


# limb_outputs out[...]
LIMB_X = 0  # x (m): mass x from the roller origin c
LIMB_Y = 1  # y (m): mass height
LIMB_X_DOT = 2  # x_dot (m/s): mass forward velocity
LIMB_Y_DOT = 3  # y_dot (m/s): mass vertical velocity
LIMB_FX = 4  # fx (N): ground reaction, forward
LIMB_FY = 5  # fy (N): ground reaction, vertical
LIMB_X_COP = 6  # x_cop (m): centre of pressure from the roller origin c
N_LIMB_OUTPUTS = 7


# energy parts out[...]
ENERGY_KINETIC = 0  # kinetic (J): kinetic energy of the mass
ENERGY_SPRING = 1  # spring (J): elastic energy of both springs
ENERGY_GRAVITATIONAL = 2  # gravitational (J): M g y
N_ENERGY_PARTS = 3


# trajectory columns data[:, ...]
COL_T = 0  # t (s): time from the upright start
COL_PHASE = 1  # phase (1): phase code: 0 SS1, 1 DS, 2 SS2, 3 FL
COL_THETA1 = 2  # theta1 (rad): limb 1 angle
COL_L1 = 3  # L1 (m): limb 1 spring length
COL_THETA1_DOT = 4  # theta1_dot (rad/s): limb 1 angular velocity
COL_L1_DOT = 5  # L1_dot (m/s): limb 1 lengthening rate
COL_THETA2 = 6  # theta2 (rad): limb 2 angle
COL_L2 = 7  # L2 (m): limb 2 spring length
COL_THETA2_DOT = 8  # theta2_dot (rad/s): limb 2 angular velocity
COL_L2_DOT = 9  # L2_dot (m/s): limb 2 lengthening rate
COL_X = 10  # x (m): mass x
COL_Y = 11  # y (m): mass height
COL_X_DOT = 12  # x_dot (m/s): mass forward velocity
COL_Y_DOT = 13  # y_dot (m/s): mass vertical velocity
COL_FX1 = 14  # fx1 (N): limb 1 ground reaction, forward
COL_FY1 = 15  # fy1 (N): limb 1 ground reaction, vertical
COL_FX2 = 16  # fx2 (N): limb 2 ground reaction, forward
COL_FY2 = 17  # fy2 (N): limb 2 ground reaction, vertical
COL_COP1 = 18  # cop1 (m): limb 1 centre of pressure (NaN off the ground)
COL_COP2 = 19  # cop2 (m): limb 2 centre of pressure (NaN off the ground)
COL_KINETIC_ENERGY = 20  # kinetic_energy (J): kinetic energy
COL_SPRING_ENERGY = 21  # spring_energy (J): elastic energy of both springs
COL_GRAVITATIONAL_ENERGY = 22  # gravitational_energy (J): M g y
COL_TOTAL_ENERGY = 23  # total_energy (J): Eq. 4, from the phase's energy kernel
COL_CONSTRAINT_X = 24  # constraint_x (m): closed-loop residual in x (double support)
COL_CONSTRAINT_Y = 25  # constraint_y (m): closed-loop residual in y (double support)
N_COLUMNS = 26

COLUMN_NAMES = (
    "t",
    "phase",
    "theta1",
    "L1",
    "theta1_dot",
    "L1_dot",
    "theta2",
    "L2",
    "theta2_dot",
    "L2_dot",
    "x",
    "y",
    "x_dot",
    "y_dot",
    "fx1",
    "fy1",
    "fx2",
    "fy2",
    "cop1",
    "cop2",
    "kinetic_energy",
    "spring_energy",
    "gravitational_energy",
    "total_energy",
    "constraint_x",
    "constraint_y",
)
COLUMN_UNITS = ("s", "1", "rad", "m", "rad/s", "m/s", "rad", "m", "rad/s", "m/s", "m", "m", "m/s", "m/s", "N", "N", "N", "N", "m", "m", "J", "J", "J", "J", "m", "m", )
