"""The model's inputs as declared once: each parameter's field, label, symbol, unit, default,
domain and meaning (derive/layout.py, through the generated layout), and the speed a gait is
solved at.  Every check, default, help text and message about a parameter reads them here,
in the unit users give it (the impact angle in degrees)."""

from __future__ import annotations

from typing import NamedTuple

from ..generated import layout as lay
from . import paper


class Declaration(NamedTuple):
    """One input: ``field`` is the name users give (a ModelParameters field, a CLI option with
    ``-`` for ``_``, an explorer key); ``low`` / ``high`` None when unbounded, ``*_closed``
    whether the bound itself is allowed; ``index`` its place in ``p`` (None: not in ``p``)."""

    field: str
    label: str
    symbol: str
    unit: str
    default: float
    meaning: str
    low: float | None
    high: float | None
    low_closed: bool
    high_closed: bool
    index: int | None

    @property
    def title(self) -> str:
        """Label and symbol, e.g. 'roller radius R'."""
        return f"{self.label} {self.symbol}"

    def contains(self, value: float) -> bool:
        """Whether ``value`` (finite, in ``unit``) lies in the declared domain."""
        if self.low is not None and not (
            value >= self.low if self.low_closed else value > self.low
        ):
            return False
        return self.high is None or (value <= self.high if self.high_closed else value < self.high)

    @property
    def domain(self) -> str:
        """The domain with its unit, as messages say it: '> 0 N/m', 'in (0, 90) deg', ''
        when unbounded."""
        if self.low is not None and self.high is not None:
            opening, closing = "[" if self.low_closed else "(", "]" if self.high_closed else ")"
            return f"in {opening}{self.low:g}, {self.high:g}{closing} {self.unit}"
        if self.low is not None:
            return f"{'>=' if self.low_closed else '>'} {self.low:g} {self.unit}"
        if self.high is not None:
            return f"{'<=' if self.high_closed else '<'} {self.high:g} {self.unit}"
        return ""

    @property
    def help(self) -> str:
        """One option's help text: title, unit and domain, e.g. 'stiffness K (N/m, > 0)'."""
        bound = f", {self.domain.removesuffix(' ' + self.unit)}" if self.domain else ""
        return f"{self.title} ({self.unit}{bound})"


#: The model parameters by field, in ``p``'s order.
PARAMETERS: dict[str, Declaration] = {
    lay.PARAM_FIELDS[i]: Declaration(
        lay.PARAM_FIELDS[i],
        lay.PARAM_LABELS[i],
        lay.PARAM_SYMBOLS[i],
        lay.PARAM_SHOWN_UNITS[i],
        lay.PARAM_SHOWN_DEFAULTS[i],
        lay.PARAM_MEANINGS[i],
        lay.PARAM_LOW[i],
        lay.PARAM_HIGH[i],
        lay.PARAM_LOW_CLOSED[i],
        lay.PARAM_HIGH_CLOSED[i],
        i,
    )
    for i in range(lay.N_PARAMS)
}

#: The mean forward speed of a gait (not in ``p``: the shooter's target), default Table 1's
#: preferred speed; its upper bound depends on g and H (parameters.MAX_FROUDE).
SPEED = Declaration(
    "speed",
    "speed",
    "v",
    "m/s",
    paper.PREFERRED.speed,
    "mean forward speed, step length / half period",
    0.0,
    None,
    False,
    False,
    None,
)

#: Every input by field: the parameters, then the speed.
INPUTS: dict[str, Declaration] = {**PARAMETERS, "speed": SPEED}


def out_of_domain(declared: Declaration, value) -> str:
    """The one-line message for ``value`` outside ``declared``'s domain."""
    return f"{declared.field} must be {declared.domain}, got {value!r}"
