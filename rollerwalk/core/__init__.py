"""The compiled core: everything numba compiles, and nothing else.

Modules here import only each other, ``rollerwalk.generated`` (the kernels rendered from
``derive/``), numpy and numba, so the numba cache digest over this folder and ``generated/``
(:mod:`rollerwalk.core.cache`) covers every source the machine code depends on.
"""
