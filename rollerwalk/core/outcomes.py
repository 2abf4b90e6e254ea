"""Named outcomes of a simulation: a run that is not gait-like stops with a reason, never a number.

Names, codes and messages are declared once in derive/layout.py (``OUTCOMES``); compiled code
uses the generated ``layout.OUT_*`` codes, Python code this enum of the same codes.
"""

from __future__ import annotations

from enum import IntEnum

from ..generated import layout as lay

Outcome = IntEnum(
    "Outcome",
    [(name.upper(), code) for code, name in enumerate(lay.OUTCOME_NAMES)],
    module=__name__,
)
Outcome.__doc__ = "How a simulation or a search ended (codes of generated/layout.py ``OUT_*``)."
Outcome.message = property(lambda self: lay.OUTCOME_MESSAGES[self], doc="One-line explanation.")
