"""Measured walking: loaders for C3D force plates, force tables and averaged curves, and the
paper's fitting procedure."""
