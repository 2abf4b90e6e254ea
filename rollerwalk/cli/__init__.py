"""Command lines: one module per command, sharing :mod:`rollerwalk.cli.common`.

``rollerwalk shoot|sweep|fit|figures ...`` (:mod:`rollerwalk.cli.main`) and
``python -m rollerwalk.shoot`` etc. run the same ``main`` functions.
"""
