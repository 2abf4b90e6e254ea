"""rollerwalk: the roller-foot spring-mass walking model (J Biomech Eng 2009, 131:011013).

>>> from rollerwalk import ModelParameters, solve
>>> gait = solve(ModelParameters(radius=0.3, stiffness=22000, angle=25.25), speed=1.35)
>>> gait.converged, round(gait.step_length, 3)
(True, 0.703)

Layers (docs/architecture.md): ``core/`` is everything numba compiles, ``model/`` the
parameters, ``solve/`` the Python API over the core, ``data/`` measured walking and fitting,
``report/`` figures, ``cli/`` the commands.
"""

__version__ = "0.1.0"

from .core.cache import configure as _configure_numba_cache

_configure_numba_cache()

from .core.outcomes import Outcome  # noqa: E402
from .model.parameters import ModelParameters, ParameterError  # noqa: E402
from .solve.gait import Gait, HalfCycle, simulate, solve  # noqa: E402
from .solve.stride import Stride, solve_stride  # noqa: E402
from .solve.trajectory import Trajectory  # noqa: E402

__all__ = [
    "Gait",
    "HalfCycle",
    "ModelParameters",
    "Outcome",
    "ParameterError",
    "Stride",
    "Trajectory",
    "__version__",
    "simulate",
    "solve",
    "solve_stride",
]
