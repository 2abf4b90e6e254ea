"""JSON that every parser accepts, for ``--json`` and the explorer's download (standard
library only: commands import it before numpy loads)."""

from __future__ import annotations

import json
import math


def strict_json(result: dict) -> str:
    """JSON that every parser accepts: a non-finite number (no gait was found, so e.g. the
    residual is infinite) becomes null, and ``not_finite`` says what it was and where."""
    replaced = {}

    def clean(value, path):
        if isinstance(value, float) and not math.isfinite(value):
            replaced[path] = repr(value)
            return None
        if isinstance(value, dict):
            return {k: clean(v, f"{path}.{k}" if path else k) for k, v in value.items()}
        if isinstance(value, (list, tuple)):
            return [clean(v, f"{path}[{i}]") for i, v in enumerate(value)]
        return value

    cleaned = clean(result, "")
    if replaced:
        cleaned["not_finite"] = replaced
    return json.dumps(cleaned, indent=2, allow_nan=False)
