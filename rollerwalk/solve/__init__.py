"""The Python API over the compiled core: simulate a half cycle, solve a periodic gait with its
Floquet multipliers, follow gaits by continuation, and map the gait space in sweeps."""
