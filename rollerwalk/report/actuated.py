"""The damped, actuated leg at Table 1's preferred gait: what each actuator does to the forces.

At R = 0.3 m, K = 22 kN/m, Theta = 25.25 deg, v = 1.35 m/s (Table 1, row 2) the leg damping is
set to a damping ratio zeta = b (L0 - L_min) / (2 sqrt(K M)) of 0.1 (the damper's coefficient
at the gait's peak compression L0 - L_min against the critical damping of the leg spring and the
mass), and the square shooter (solve/actuated.py) solves one actuator, the hip torque or the
push-off, for the speed.  Each gait's stance is described by the features people's forces are
compared by: the two vertical peaks with their % of stance, the mid-stance trough
and the braking and propulsive extremes of Fx.  A sweep along the damping, each channel solved,
shows where the damped gaits become stable.  ``make figures`` writes the CSVs and figure;
results_doc describes them.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd

from ..data.fit import FitError, fit
from ..data.shipped import TRIALS
from ..model.parameters import ModelParameters
from ..solve.periodic import solve
from ..solve.sweep import Grid
from .plotting import plt
from .studies import (
    PREFERRED,
    SPEED,
    shipped_trial,
    stance_rows,
    sweep_table,
    write_csv,
)

#: Damping ratio of the study, and the actuators it solves in turn.
ZETA = 0.1
CHANNELS = ("hip-torque", "push-off")
PASSIVE = "none (passive)"
#: One colour per channel in every panel of the figure.
CHANNEL_COLOURS = dict(zip((PASSIVE, *CHANNELS), ("tab:blue", "tab:orange", "tab:green")))
#: Leg damping (N s/m^2) the stability sweeps follow, each channel solved: (start, stop, count).
DAMPING_SERIES = (0.0, 10000.0, 41)


def _peaks(pct, fy) -> tuple[int, int]:
    """Indices of the vertical force's largest value in the first and in the second half of
    stance."""
    first = pct <= 50.0
    return int(np.argmax(np.where(first, fy, -np.inf))), int(
        np.argmax(np.where(first, -np.inf, fy))
    )


def peak_ratio(pct, fy) -> float:
    """First / second vertical peak of a stance (``fy`` over % stance ``pct``)."""
    i1, i2 = _peaks(pct, fy)
    return float(fy[i1] / fy[i2])


def stance_features(gait) -> dict[str, float]:
    """Fy peaks of the first and second half of stance, the trough between them (BW) and the
    braking (min) and propulsive (max) Fx (BW), each with its % of stance."""
    s = gait.stance()
    bw = gait.params.body_weight
    pct, fx, fy = s["percent"], s["fx"] / bw, s["fy"] / bw
    i1, i2 = _peaks(pct, fy)
    between = np.flatnonzero((pct >= pct[i1]) & (pct <= pct[i2]))
    trough = int(between[np.argmin(fy[between])])
    brake, propel = int(np.argmin(fx)), int(np.argmax(fx))
    named = dict(fy_first=i1, fy_second=i2, fy_trough=trough, fx_brake=brake, fx_propel=propel)
    out = {}
    for name, index in named.items():
        out[name] = float((fy if name.startswith("fy") else fx)[index])
        out[name + "_percent"] = float(pct[index])
    out["peak_ratio"] = out["fy_first"] / out["fy_second"]
    return out


def _solve(damping: float, channel: str | None):
    params = replace(ModelParameters(**PREFERRED), damping=damping)
    return solve(params, SPEED, solve_for=channel)


def damping_for_ratio(channel: str, zeta: float = ZETA) -> float:
    """The leg damping b (N s/m^2) whose gait (``channel`` solved) has damping ratio ``zeta``:
    fixed-point iteration on the peak compression (it moves by < 1 % per step here)."""
    p = ModelParameters(**PREFERRED)
    critical = 2.0 * math.sqrt(p.stiffness * p.mass)
    b = zeta * critical / 0.04
    for _ in range(6):
        gait = _solve(b, channel)
        b_next = zeta * critical / gait.peak_compression
        if abs(b_next - b) < 1e-6 * b:
            break
        b = b_next
    return b


def actuation_study(out: Path) -> dict:
    """The passive gait and each channel's gait at zeta = ZETA, their stance features, and the
    largest |multiplier| along DAMPING_SERIES (one sweep per channel,
    ``actuation_sweep_CHANNEL.csv``); CSVs ``actuation_stance.csv`` and
    ``actuation_stability.csv``."""
    passive = _solve(0.0, None)
    rows = [dict(channel=PASSIVE, gait=passive, features=stance_features(passive))]
    stance = stance_rows((0,), passive)
    for code, channel in enumerate(CHANNELS, start=1):
        gait = _solve(damping_for_ratio(channel), channel)
        rows.append(dict(channel=channel, gait=gait, features=stance_features(gait)))
        stance += stance_rows((code,), gait)
    write_csv(
        out / "actuation_stance.csv",
        ["channel", "percent_stance", "fx_bw", "fy_bw", "cop"],
        stance,
    )
    series = damping_series(out)
    write_csv(
        out / "actuation_stability.csv",
        ["damping", "largest_multiplier_hip_torque", "largest_multiplier_push_off"],
        series,
    )
    fits = fit_study()
    pd.DataFrame(fits, columns=list(FIT_COLUMNS)).to_csv(
        out / "actuation_fits.csv", index=False, float_format="%.8g"
    )
    return dict(rows=rows, series=series, fits=fits)


def damping_series(out: Path, workers=None) -> list[tuple[float, ...]]:
    """(b, the largest |multiplier| with each channel solved) along DAMPING_SERIES (nan where
    no gait): a sweep of the variant per channel, continuation along b."""
    start, stop, count = DAMPING_SERIES
    damping = tuple(float(b) for b in np.linspace(start, stop, count))
    largest = []
    for channel in CHANNELS:
        grid = Grid(
            **{key: (value,) for key, value in PREFERRED.items()},
            speed=(SPEED,),
            damping=damping,
            solve_for=channel,
        )
        table = sweep_table(out / f"actuation_sweep_{channel}.csv", grid, workers)
        largest.append(table["max_nontrivial_multiplier"].to_numpy(dtype=float))
    return [(b, *(float(column[k]) for column in largest)) for k, b in enumerate(damping)]


#: Decimals the fit study keeps of each solved actuator (N m, m): a micro-newton-metre, a
#: nanometre.
SOLVED_DIGITS = {"hip-torque": 6, "push-off": 9}
#: The fit study's columns (actuation_fits.csv).
FIT_COLUMNS = (
    "trial",
    "channel",
    "data_peak_ratio",
    "damping",
    "damping_ratio",
    "solved",
    "stiffness",
    "angle",
    "paper_rms_fx",
    "paper_rms_fy",
    "rms_fx",
    "rms_fy",
    "delta_aic",
)


def fit_study() -> list[dict]:
    """The shipped trials fitted with the damped, actuated leg beside the paper's model, each
    actuator solved in turn (``rollerwalk fit --variant damped_actuated``, no intervals)."""
    fits = []
    for trial in TRIALS:
        data, height = shipped_trial(trial)
        for channel in CHANNELS:
            row = dict(
                trial=trial.label,
                channel=channel,
                data_peak_ratio=peak_ratio(data.percent, data.fy_mean),
            )
            try:
                result = fit(
                    data,
                    height=height,
                    variant="damped_actuated",
                    solve_for=channel,
                    intervals=False,
                )
            except FitError as error:
                fits.append({**row, "error": str(error)})
                continue
            c, p = result.comparison, result.params
            fits.append(
                {
                    **row,
                    # to a resolution: at b = 0 these are the shooters' rounding (1e-9 N m,
                    # 1e-13 m), which would differ from one machine to the next
                    "damping": round(p.damping, 3),
                    "damping_ratio": round(c["damping_ratio"], 6),
                    "solved": round(getattr(p, result.gait.solved_for), SOLVED_DIGITS[channel]),
                    "stiffness": p.stiffness,
                    "angle": p.angle,
                    "paper_rms_fx": c["paper"].get("rms_fx_percent_bw", math.nan),
                    "paper_rms_fy": c["paper"].get("rms_fy_percent_bw", math.nan),
                    "rms_fx": c["damped_actuated"]["rms_fx_percent_bw"],
                    "rms_fy": c["damped_actuated"]["rms_fy_percent_bw"],
                    "delta_aic": math.nan if c["delta_aic"] is None else c["delta_aic"],
                }
            )
    return fits


def _fit_lines(fits: list[dict]) -> list[str]:
    """The fit study's paragraph and table (markdown_lines)."""
    lines = [
        "",
        "### Fits of the shipped trials with both models",
        "",
        "`rollerwalk fit --variant damped_actuated --solve-for CHANNEL` fits K, Theta and the "
        "leg damping b, the channel solved for the speed, by Gauss-Newton on the exact gradient "
        "from the paper's fit (b = 0, where the two models are the same gait); delta AIC is "
        "the variant's Akaike criterion less the paper model's on the independent residuals "
        "(docs/fitting.md; below -2 favours the variant):",
        "",
        "| trial | actuator solved | b (N s/m^2) | zeta | solved value | K (N/m) | Theta (deg) "
        "| Fx rms paper -> variant (% BW) | Fy rms paper -> variant | delta AIC |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for f in fits:
        if "error" in f:
            lines.append(f"| {f['trial']} | {f['channel']} | no fit: {f['error']} |||||||")
            continue
        solved = (
            f"tau {f['solved']:.3f} N m"
            if f["channel"] == "hip-torque"
            else f"dL {1000 * f['solved']:.3f} mm"
        )
        lines.append(
            f"| {f['trial']} | {f['channel']} | {f['damping']:.0f} | {f['damping_ratio']:.3f} | "
            f"{solved} | {f['stiffness']:.0f} | {f['angle']:.2f} | {f['paper_rms_fx']:.2f} -> "
            f"{f['rms_fx']:.2f} | {f['paper_rms_fy']:.2f} -> {f['rms_fy']:.2f} | "
            f"{f['delta_aic']:+.1f} |"
        )
    undamped = [f for f in fits if "error" not in f and f["damping_ratio"] < 0.01]
    ratios = ", ".join(f"{f['trial']} {f['data_peak_ratio']:.3f}" for f in fits[:: len(CHANNELS)])
    lines += [
        "",
        f"In {len(undamped)} of {len(fits)} fits the damping ratio stays below 0.01: the fit "
        "keeps (nearly) the paper's model. The data's first / second vertical peak ratios are "
        f"{ratios}; the hip torque channel raises the first peak (table above), so it can only "
        "help where people's first peak is the higher, as in fast walking (docs/fitting.md: "
        "the adult fast-speed set).",
        "",
    ]
    return lines


def actuation_figure(study: dict, out: Path) -> None:
    """Fx, Fy over % stance for each channel, and the damping series' stability."""
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), constrained_layout=True)
    for row in study["rows"]:
        g = row["gait"]
        s = g.stance()
        bw = g.params.body_weight
        label = row["channel"]
        if g.solved_for is not None:
            value = getattr(g.params, g.solved_for)
            unit = "N m" if g.solved_for == "hip_torque" else "mm"
            value = value if g.solved_for == "hip_torque" else 1000 * value
            label += f" ({value:.3g} {unit}, zeta {g.damping_ratio:.2f})"
        colour = CHANNEL_COLOURS[row["channel"]]
        axes[0].plot(s["percent"], s["fx"] / bw, color=colour, label=label)
        axes[1].plot(s["percent"], s["fy"] / bw, color=colour, label=label)
    series = np.array(study["series"])
    for k, channel in enumerate(CHANNELS, start=1):
        colour = CHANNEL_COLOURS[channel]
        axes[2].plot(series[:, 0], series[:, k], ".-", color=colour, label=f"{channel} solved")
    axes[2].axhline(1.0, color="k", lw=0.8)
    axes[0].set(xlabel="% stance", ylabel="Fx (BW)")
    axes[1].set(xlabel="% stance", ylabel="Fy (BW)")
    axes[2].set(xlabel="leg damping b (N s/m^2)", ylabel="largest |Floquet multiplier|")
    for ax in axes:
        ax.legend(fontsize=7)
    fig.suptitle(
        f"The damped, actuated leg at Table 1's preferred gait (R {PREFERRED['radius']:g} m, "
        f"K {PREFERRED['stiffness'] / 1000:g} kN/m, {PREFERRED['angle']:g} deg, {SPEED:g} m/s)"
    )
    fig.savefig(out / "actuation.png", dpi=110)
    plt.close(fig)


def _at(features: dict, name: str) -> str:
    return f"{features[name]:.3f} @ {features[name + '_percent']:.1f}"


def markdown_lines(study: dict, image) -> list[str]:
    """The docs/results.md section."""
    lines = [
        "## The damped, actuated leg (not in the paper)",
        "",
        "A compression-weighted leg damper, a hip torque and a push-off "
        "(derive/actuation.py, docs/physics.md), at Table 1's preferred parameters and speed, "
        f"the damping set to a damping ratio zeta = b (L0 - L_min) / (2 sqrt(K M)) = {ZETA:g} "
        "and one actuator solved for the speed by the square shooter:",
        "",
        "| actuator solved | b (N s/m^2) | solved value | step (m) | cadence (steps/s) | "
        "Fy 1st peak (BW @ %) | Fy 2nd peak | 1st / 2nd | trough | Fx braking | "
        "Fx propulsive | largest abs(multiplier) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for row in study["rows"]:
        g, f = row["gait"], row["features"]
        if g.solved_for is None:
            value = "-"
        elif g.solved_for == "hip_torque":
            value = f"tau {g.params.hip_torque:.3f} N m"
        else:
            value = f"dL {1000 * g.params.push_off:.3f} mm"

        lines.append(
            f"| {row['channel']} | {g.params.damping:.0f} | {value} | {g.step_length:.4f} | "
            f"{g.cadence:.4f} | {_at(f, 'fy_first')} | {_at(f, 'fy_second')} | "
            f"{f['peak_ratio']:.3f} | "
            f"{_at(f, 'fy_trough')} | {_at(f, 'fx_brake')} | {_at(f, 'fx_propel')} | "
            f"{np.max(np.abs(g.multipliers)):.3f} |"
        )
    passive, torque, push = (row["features"] for row in study["rows"])
    series = np.array(study["series"])

    def onset(k):
        stable = series[series[:, k] <= 1.0, 0]
        return f"{stable.min():g}" if stable.size else "none of the series"

    lines += [
        "",
        image("actuation", "Stance forces of the damped, actuated leg and its stability"),
        "",
        "What each channel moves (the passive model's curves are mirror-symmetric: first / "
        f"second peak {passive['peak_ratio']:.3f}, braking = propulsion):",
        "",
        f"* **hip torque** makes the first vertical peak the higher one "
        f"({torque['peak_ratio']:.3f}; people: about 0.96 slow, 1.11 fast, 1.19 very fast) and "
        f"moves it earlier ({passive['fy_first_percent']:.1f} -> "
        f"{torque['fy_first_percent']:.1f} % of stance), deepens braking "
        f"({passive['fx_brake']:.3f} -> {torque['fx_brake']:.3f} BW) and leaves the trough "
        f"about where it was ({passive['fy_trough']:.3f} -> {torque['fy_trough']:.3f} BW);",
        f"* **push-off** raises the trough ({passive['fy_trough']:.3f} -> "
        f"{push['fy_trough']:.3f} BW) and the propulsive peak "
        f"({passive['fx_propel']:.3f} -> {push['fx_propel']:.3f} BW), first / second ratio "
        f"{push['peak_ratio']:.3f}. Its rest-length change is a step at the other limb's "
        "touchdown, so the trailing limb's force jumps by K dL there (the figure's step near "
        f"{push['fy_second_percent']:.0f} % of stance, where its second 'peak' sits): a "
        "smooth push-off profile would be the next refinement.",
        "",
        "Damping stabilises the preferred gait, which the passive model leaves unstable (flip "
        f"multiplier near -1.9): along b = {series[0, 0]:g}-{series[-1, 0]:g} N s/m^2 "
        f"(figure, right) the largest abs(multiplier) falls below 1 from b = {onset(1)} "
        f"(hip torque solved) and b = {onset(2)} N s/m^2 (push-off solved), read off a sweep "
        f"along b in steps of {series[1, 0] - series[0, 0]:g} N s/m^2 (`rollerwalk sweep "
        f"--damping {series[0, 0]:g}:{series[-1, 0]:g}:{len(series)} --solve-for CHANNEL`, "
        f"continuation along b; {np.isfinite(series[:, 1:]).sum()} of {series[:, 1:].size} "
        "points a converged gait): the onset lies between that value and the one before it.",
    ]
    if "fits" in study:
        lines += _fit_lines(study["fits"])
    return lines
