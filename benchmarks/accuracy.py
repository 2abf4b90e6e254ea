"""Time at equal accuracy: each peer's time at one end-state error, from its tolerance rows.

A peer's rows (one per tolerance) give (end-state error, time) points; its time at a target
error is the log-log interpolation between the two rows whose errors bracket the target, or
the cheapest row at least as accurate as the target when that is cheaper (a tighter row can
cost less where the step count does not change); none when no row is as accurate.
"""

from __future__ import annotations

import math

#: errors are floored here before their logarithm (an end state equal to the reference)
ERROR_FLOOR = 1e-300


def time_at_error(rows, target: float) -> tuple[float, str] | None:
    """``rows``: [(tolerance, end-state error, time s)] of one peer.  Its time at ``target``
    and how it was found; None when no row is as accurate."""
    rows = sorted(rows, key=lambda row: row[1])
    candidates = [(time, f"row tol {tol:.3g}") for tol, error, time in rows if error <= target]
    if not candidates:
        return None
    for (tol_a, err_a, t_a), (tol_b, err_b, t_b) in zip(rows, rows[1:]):
        if err_a < target < err_b and min(t_a, t_b) > 0:
            a, b = math.log(max(err_a, ERROR_FLOOR)), math.log(err_b)
            w = (math.log(target) - a) / (b - a)
            time = math.exp((1 - w) * math.log(t_a) + w * math.log(t_b))
            candidates.append((time, f"interpolated, tol {tol_a:.3g} to {tol_b:.3g}"))
    return min(candidates)


def equal_accuracy(peers: dict, reference: str) -> dict:
    """Each family's time (min) at the end-state error of row ``reference`` and its ratio to
    the time of ``reference``'s family there; a family with no row as accurate gets None."""
    families: dict[str, list] = {}
    for entry in peers.values():
        families.setdefault(entry["family"], []).append(
            (entry["tolerance"], entry["end_state_error"], entry["min_s"])
        )
    target = peers[reference]["end_state_error"]
    ours, _ = time_at_error(families[peers[reference]["family"]], target)
    out = {}
    for family, rows in families.items():
        found = time_at_error(rows, target)
        out[family] = (
            None
            if found is None
            else dict(time_s=found[0], ratio_to_reference=found[0] / ours, found=found[1])
        )
    return dict(reference=reference, target_error=target, families=out)
