"""Figures and generated documents: the paper's figures, our maps, docs/results.md."""
