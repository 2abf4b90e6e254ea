"""rollerwalk: the roller-foot spring-mass walking model (J Biomech Eng 2009, 131:011013)."""

from .numba_cache import configure as _configure_numba_cache

_configure_numba_cache()
