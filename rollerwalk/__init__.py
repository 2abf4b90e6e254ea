"""rollerwalk: the roller-foot spring-mass walking model (J Biomech Eng 2009, 131:011013).

>>> from rollerwalk import ModelParameters, solve
>>> gait = solve(ModelParameters(radius=0.3, stiffness=22000, angle=25.25), speed=1.35)
>>> gait.converged, round(gait.step_length, 3)
(True, 0.703)
"""

from .numba_cache import configure as _configure_numba_cache

_configure_numba_cache()

from .gait import Gait, HalfCycle, simulate, solve  # noqa: E402
from .outcomes import Outcome  # noqa: E402
from .parameters import ModelParameters, ParameterError  # noqa: E402
from .trajectory import Trajectory  # noqa: E402

__all__ = ["Gait", "HalfCycle", "ModelParameters", "Outcome", "ParameterError", "Trajectory",
           "simulate", "solve"]
__version__ = "0.1.0"
