"""The model as users give it: validated parameters (SI units, impact angle in degrees) and the
paper's Table 1 values."""
