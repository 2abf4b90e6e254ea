"""Named outcomes of a simulation: a run that is not gait-like stops with a reason, never a number."""

from __future__ import annotations

from enum import IntEnum


class Outcome(IntEnum):
    OK = 0
    TAKEOFF = 1
    FALLING_BACKWARD = 2
    BOTTOM_OUT = 3
    LEADING_UNLOAD = 4
    TIME_LIMIT = 5
    INTEGRATION_FAILURE = 6
    INVALID_START = 7
    NOT_CONVERGED = 8

    @property
    def message(self) -> str:
        return _MESSAGES[self]


_MESSAGES = {
    Outcome.OK: "half cycle completed",
    Outcome.TAKEOFF: "take-off in single support: the stance spring reached its slack length "
                     "before the step was done",
    Outcome.FALLING_BACKWARD: "falling backward: the stance limb's angular velocity reached zero "
                              "before the half cycle ended",
    Outcome.BOTTOM_OUT: "bottoming out: the mass reached roller-centre height",
    Outcome.LEADING_UNLOAD: "leading limb unloaded in double support: its spring reached slack "
                            "length before the trailing one",
    Outcome.TIME_LIMIT: "no event before the time limit",
    Outcome.INTEGRATION_FAILURE: "integration failed (step size underflow or non-finite state)",
    Outcome.INVALID_START: "invalid start: the stance spring must be compressed (0 < L < L0) and "
                           "the swing roller above the ground (L cos(theta) > L0 cos(Theta))",
    Outcome.NOT_CONVERGED: "no periodic gait: the shooter's residual stalled above tolerance "
                           "from every start",
}
