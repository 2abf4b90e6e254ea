"""The Table 1 residual study's figure and its section of docs/results.md (the numbers:
:mod:`rollerwalk.report.table1_residual`).

    python -m rollerwalk.report.table1_residual_doc [OUT]

computes the study, writes OUT/table1_residual.json and OUT/table1_residual.png (OUT:
figures) and prints the section.
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..model import paper
from ..solve.periodic import solve
from . import table1_residual as study_module
from .plotting import plt
from .table1_residual import ROUNDING

ROW_COLOURS = ("tab:blue", "tab:orange", "tab:green")
NAME = "table1_residual"
#: The last run of hypothesis (f), the paper's integration tolerance (benchmarks/
#: table1_ode45.py: it needs derive.reference, outside the package); absent in an install.
TOLERANCE_RUN = Path(__file__).resolve().parents[2] / "benchmarks" / "table1_ode45.json"


def figure(study: dict, out: Path) -> None:
    """OUT/table1_residual.png: cadence less the printed one (steps/s) along each row's
    branch, one panel per hypothesis, the rounding band shaded; dots at each row's fit, a
    dashed line at the shared value."""
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5), constrained_layout=True)
    band = study["rounding"]
    for ax, h in zip(axes.flat, study["hypotheses"]):
        for colour, row, table_row in zip(ROW_COLOURS, h["rows"], paper.TABLE1):
            branch = row["branch"]
            d = np.array(branch["cadence"]) - table_row.cadence
            ax.plot(branch["value"], d, color=colour, label=f"{row['speed']} m/s")
            if row["fit"] is not None:
                ax.plot(row["fit"]["value"], 0.0, "o", color=colour)
        ax.axvline(h["rows"][0]["printed"], color="0.5", lw=0.8, ls=":")
        if h["shared"]:
            ax.axvline(h["shared_fit"]["value"], color="k", lw=0.9, ls="--")
        unit = f" ({h['unit']})" if h["unit"] else ""
        ax.set(title=h["label"], xlabel=f"{h['symbol']}{unit}")
    ax = axes.flat[len(study["hypotheses"])]
    for colour, table_row, *rows in zip(
        ROW_COLOURS, paper.TABLE1, *(s["rows"] for s in study["speed_definitions"])
    ):
        branch = rows[0]["branch"]
        d = np.array(branch["cadence"]) - table_row.cadence
        ax.plot(np.array(branch["mean_speed"]) / table_row.speed, d, color=colour)
        for marker, row in zip("o^", rows):
            if row["fit"] is not None:
                fit = row["fit"]
                ax.plot(fit["mean_speed"] / table_row.speed, fit["d_cadence"], marker, color=colour)
    ax.axvline(1.0, color="0.5", lw=0.8, ls=":")
    ax.set(
        title="(b) the printed speed read at upright (o) or heel strike (^)",
        xlabel="mean speed / printed speed",
    )
    for ax in axes.flat:
        ax.axhspan(-band, band, color="0.85", zorder=0)
        ax.axhline(0.0, color="0.6", lw=0.6)
        ax.set_ylabel("cadence - printed (steps/s)")
        ax.title.set_fontsize(9)
    axes.flat[0].legend(fontsize=8)
    fig.suptitle(
        "Table 1's residual along each row's branch (grey band: the printed cadence's rounding;"
        " dotted: the printed model)",
        fontsize=10,
    )
    fig.savefig(out / f"{NAME}.png", dpi=110)
    plt.close(fig)


def _triple(values, spec: str) -> str:
    """Three numbers (or "-" for None) joined by " / "."""
    return " / ".join("-" if v is None else format(v, spec) for v in values)


def _window_text(h: dict) -> str:
    """A hypothesis's common rounding window, or how far the rows' windows miss each other."""
    if h["common_window"] is not None:
        lo, hi = h["common_window"]
        return f"{lo:.4g} to {hi:.4g}"
    if h["window_gap"] is None:
        return "none (a row has no window)"
    return f"none (a gap of {h['window_gap']:.2g})"


def _shared_window(h: dict) -> str:
    """Whether one value lies in every row's rounding window, as a clause."""
    if h["common_window"] is not None:
        lo, hi = h["common_window"]
        return f"Every row rounds to the printed digits for {h['symbol']} = {lo:.5g} to {hi:.5g}"
    return f"No value is inside all three rows' windows (they miss by {h['window_gap']:.2g})"


def _fit_rows(study: dict) -> list[str]:
    """The table of fits: each hypothesis's value per row, its windows and its shared fit."""
    lines = [
        "| hypothesis | value giving each row's printed cadence (1.07 / 1.35 / 1.59 m/s) "
        "| each row's rounding window | one value for all rows | cadence left (steps/s) "
        "| step length left (m) |",
        "|---|---|---|---|---|---|",
    ]
    for h in study["hypotheses"]:
        values = [None if r["fit"] is None else r["fit"]["value"] for r in h["rows"]]
        windows = " / ".join(
            "-" if r["window"] is None else f"{r['window'][0]:.4g} to {r['window'][1]:.4g}"
            for r in h["rows"]
        )
        unit = f" {h['unit']}" if h["unit"] else ""
        shared = cadence = step = "(per row)"
        if h["shared"]:
            fit = h["shared_fit"]
            shared = f"{h['symbol'].split(' ')[0]} = {fit['value']:.4g}{unit}"
            cadence = _triple([r["d_cadence"] for r in fit["rows"]], "+.4f")
            step = _triple([r["d_step"] for r in fit["rows"]], "+.4f")
        lines.append(
            f"| {h['label']}: {h['symbol']} | {_triple(values, '.4g')}{unit} | {windows}; "
            f"all rows: {_window_text(h)} | {shared} | {cadence} | {step} |"
        )
    for s in study["speed_definitions"]:
        fits = [r["fit"] for r in s["rows"]]
        lines.append(
            f"| (b) the printed speed read at {s['section']}: the mean speed "
            f"| {_triple([None if f is None else f['mean_speed'] for f in fits], '.4g')} m/s "
            f"| - | (no free value) "
            f"| {_triple([None if f is None else f['d_cadence'] for f in fits], '+.4f')} "
            f"| {_triple([None if f is None else f['d_step'] for f in fits], '+.4f')} |"
        )
    return lines


def _signature_rows(study: dict) -> list[str]:
    """The table of signatures: each hypothesis's change of the other measures at its fit
    (the shared value, else each row's own), slow / preferred / fast."""
    lines = [
        "| hypothesis, at | double support (ms) | double support (% stance) | stance (ms) "
        "| peak Fy (BW) | mid-stance trough Fy (BW) | braking Fx (BW) | total energy (J) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    entries = [
        (
            f"{h['label']}, {'the shared value' if h['shared'] else 'each row'}",
            h["shared_fit"]["rows"] if h["shared"] else [r["fit"] for r in h["rows"]],
        )
        for h in study["hypotheses"]
    ] + [
        (f"(b) the speed read at {s['section']}, each row", [r["fit"] for r in s["rows"]])
        for s in study["speed_definitions"]
    ]
    for label, fits in entries:
        cells = []
        for name, factor, spec in (
            ("double_support_time", 1e3, "+.1f"),
            ("double_support_percent", 1.0, "+.2f"),
            ("stance_time", 1e3, "+.1f"),
            ("peak_fy_bw", 1.0, "+.3f"),
            ("trough_fy_bw", 1.0, "+.3f"),
            ("min_fx_bw", 1.0, "+.3f"),
            ("total_energy", 1.0, "+.1f"),
        ):
            cells.append(
                _triple([None if f is None else factor * f["delta"][name] for f in fits], spec)
            )
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return lines


def _product_bounds(row) -> tuple[float, float]:
    """The range of step length x cadence (m/s) over the printed digits' rounding."""
    d = ROUNDING
    return (row.step_length - d) * (row.cadence - d), (row.step_length + d) * (row.cadence + d)


def _product_ranges() -> str:
    return " / ".join("{:.3f}-{:.3f}".format(*_product_bounds(r)) for r in paper.TABLE1)


def _products_contain_speeds() -> bool:
    return all(lo <= r.speed <= hi for r in paper.TABLE1 for lo, hi in [_product_bounds(r)])


def _closeness(h: dict) -> float:
    """A shared hypothesis's worst misfit at the value nearest to every row's window, in
    rounding units (<= 1: it closes the table)."""
    return h["nearest"]["worst"] if "nearest" in h else float("inf")


def _fitted(rows, name: str = "value") -> list:
    """Each row's fit's ``name``, None where the branch never reached the printed cadence."""
    return [None if r["fit"] is None else r["fit"][name] for r in rows]


def _gravity_line(g: dict, base: list[float]) -> str:
    shift = [r["probe"]["d_cadence"] - b for r, b in zip(g["rows"], base)]
    wrong_way = all(s * b > 0 for s, b in zip(shift, base))
    verdict = "is ruled out" if g["common_window"] is None and wrong_way else "is not ruled out"
    return (
        f"* **(d) gravity {verdict}.** Closing the cadence needs g = "
        f"{_triple(_fitted(g['rows']), '.3g')} m/s^2; g = 9.80 instead of 9.81 moves the "
        f"cadence by {_triple(shift, '+.4f')} steps/s ("
        f"{'the wrong way, and ' if wrong_way else ''}"
        f"{abs(base[1] / shift[1]):.0f} times too little at 1.35 m/s)."
    )


def _angle_line(angle: dict) -> str:
    least = [math.inf if r["window"] is None else min(map(abs, r["window"])) for r in angle["rows"]]
    digits = [0.5 * 10.0 ** -len(repr(row.angle).split(".")[1]) for row in paper.TABLE1]
    grid = ", ".join(f"{r['speed']:g}" for r, m in zip(angle["rows"], least) if m <= 0.125)
    closes = [d >= m for d, m in zip(digits, least)]
    return (
        f"* **(c) a rounded angle {'is ruled out' if not any(closes) else 'closes some rows'}.**"
        f" Each row needs dTheta = {_triple(_fitted(angle['rows']), '+.3f')} deg, and at least "
        f"{_triple(least, '.3f')} deg to reach its rounding window; rounding to the printed "
        f"digits moves an angle by at most {_triple(digits, 'g')} deg, which reaches "
        f"{'no' if not any(closes) else 'some'} row's window. Even angles on a 0.25 deg grid "
        "(as 25.25 suggests), off by up to 0.125 deg, would reach the windows of the rows at "
        f"{grid or 'no'} m/s only."
    )


_MEAN = "containing every printed speed: the printed speed is the mean speed"


def _speed_line(up: dict, down: dict) -> str:
    mean = _products_contain_speeds()
    far = all(f is not None and abs(f) > ROUNDING for f in _fitted(up["rows"], "d_cadence"))
    verdict = "is ruled out" if mean and far else "is not ruled out"
    return (
        f"* **(b) another speed definition {verdict}.** The printed rows' own step length x "
        f"cadence is {_triple([r.step_length * r.cadence for r in paper.TABLE1], '.3f')} m/s "
        f"({_product_ranges()} with the digits' rounding), "
        f"{_MEAN if mean else 'not containing each printed speed'}. Read as the speed at "
        "upright (the shooter's section: ours is "
        f"{_triple([r['printed_section_speed'] for r in up['rows']], '.3f')} m/s), it leaves "
        f"the cadence {_triple(_fitted(up['rows'], 'd_cadence'), '+.3f')} steps/s off; read at "
        f"heel strike (ours {_triple([r['printed_section_speed'] for r in down['rows']], '.3f')}"
        f" m/s) {_triple(_fitted(down['rows'], 'd_cadence'), '+.3f')} ('-': the family ends "
        "first)."
    )


#: The printed stiffnesses' rounding, read as printed to the thousand (N/m).
K_ROUNDING = 500.0


def _stiffness_rounding(h: dict) -> str:
    """Which rows' windows a rounding of the printed K (K_ROUNDING) reaches, as a sentence."""
    reach = [
        f"{r['speed']:g}"
        for r, row in zip(h["rows"], paper.TABLE1)
        if r["window"] is not None and r["window"][1] >= 1 - K_ROUNDING / row.stiffness
    ]
    return (
        f"The printed K, if rounded to the thousand (+-{K_ROUNDING:g} N/m), may be off by "
        f"{_triple([100 * K_ROUNDING / row.stiffness for row in paper.TABLE1], '.1f')} %: that "
        f"reaches the windows of the rows at {', '.join(reach) or 'no'} m/s only. "
    )


def _shared_line(h: dict) -> str:
    fit, near = h["shared_fit"], h.get("nearest")
    worst = max(fit["rows"], key=lambda r: abs(r["d_cadence"]))
    unit = f" {h['unit']}" if h["unit"] else ""
    line = (
        f"* **{h['label']}: {h['symbol']}.** The rows' own values are "
        f"{_triple(_fitted(h['rows']), '.4g')}{unit}. The least-squares value "
        f"{fit['value']:.4g}{unit} leaves up to {worst['d_cadence']:+.4f} steps/s "
        f"({worst['speed']} m/s). "
    )
    if h["kind"] == "ratio":
        line += _stiffness_rounding(h)
    if near is None:
        return line + "A row has no rounding window within the branch."
    state = (
        "puts every row inside its rounding window"
        if near["worst"] <= 1
        else f"leaves the worst row {near['worst']:.3g} rounding units off"
    )
    mass = (
        f" (f = {near['value']:.4g} is the printed K with M = {80.0 / near['value']:.1f} kg.)"
        if h["kind"] == "ratio"
        else ""
    )
    return line + (
        f"{_shared_window(h)}; the value nearest to all three, {near['value']:.5g}{unit}, "
        f"{state} (of 0.005 steps/s or m).{mass}"
    )


def _verdicts(study: dict) -> list[str]:
    """The findings, each from the study's numbers."""
    by_key = {h["key"]: h for h in study["hypotheses"]}
    base = [b["d_cadence"] for b in study["baseline"]]
    shared = sorted((h for h in study["hypotheses"] if h["shared"]), key=_closeness)
    return [
        _gravity_line(by_key["gravity"], base),
        _angle_line(by_key["angle"]),
        _speed_line(*study["speed_definitions"]),
        *(_shared_line(h) for h in shared),
        *_tolerance_lines(base),
        _summary(shared),
    ]


def _tolerance_lines(base) -> list[str]:
    """Hypothesis (f) from its last run (TOLERANCE_RUN), or nothing where there is none."""
    if not TOLERANCE_RUN.is_file():
        return []
    run = json.loads(TOLERANCE_RUN.read_text())
    rows = run["rows"]
    moved = max(abs(r[name]["d_cadence"]) for r in rows for name in ("square", "four"))
    verdict = "is ruled out" if moved < 0.5 * min(abs(b) for b in base) else "is not ruled out"
    return [
        f"* **(f) the paper's integration tolerance {verdict}** (`benchmarks/table1_ode45.py`,"
        " its last run). Shot with the Dormand-Prince 5(4) pair of MATLAB's ode45 at its "
        f"default tolerances (RelTol {run['integration']['rtol']:g}, AbsTol "
        f"{run['integration']['atol']:g}; SciPy's RK45 on derive.reference's lambdified "
        "model), the cadence moves by "
        f"{_triple([r['square']['d_cadence'] for r in rows], '+.4f')} steps/s with fsolve's "
        "square problem (L2(tf) = L1(0) and the mean speed, as the paper states it) and by "
        f"{_triple([r['four']['d_cadence'] for r in rows], '+.4f')} with our four residuals "
        "by least squares, against a residual of "
        f"{_triple([-d for d in base], '+.4f')}."
    ]


def _summary(shared: list[dict]) -> str:
    """Which shared hypotheses come closest, and how their signatures tell them apart at the
    preferred speed."""
    best, second = shared[0], shared[1]

    def grows(h):  # each row's own value farther from the printed one than the slower row's
        if any(r["fit"] is None for r in h["rows"]):
            return False
        away = [abs(r["fit"]["value"] - r["printed"]) for r in h["rows"]]
        return all(a < b for a, b in zip(away, away[1:]))

    trend = (
        "both need the change to grow with speed"
        if grows(best) and grows(second)
        else "the change each row needs does not grow with speed for both"
    )

    inside = (
        "neither puts all three rows strictly inside their rounding windows"
        if best["nearest"]["worst"] > 1
        else f"{best['label']} puts all three rows inside their rounding windows"
    )

    def sign(h):
        d = h["shared_fit"]["rows"][1]["delta"]
        return (
            f"{h['label']} lengthens double support by {1e3 * d['double_support_time']:.1f} ms "
            f"with the stance time changed by {1e3 * d['stance_time']:+.1f} ms, peak Fy "
            f"{d['peak_fy_bw']:+.3f} BW, mid-stance trough {d['trough_fy_bw']:+.3f} BW, total "
            f"energy {d['total_energy']:+.1f} J"
        )

    return (
        f"* **What the evidence favours.** {best['label']} comes closest (worst row "
        f"{best['nearest']['worst']:.2f} rounding units at {best['symbol']} = "
        f"{best['nearest']['value']:.4g}), then {second['label']} "
        f"({second['nearest']['worst']:.2f} at {second['nearest']['value']:.4g}); "
        f"{inside}, and {trend}. At 1.35 "
        f"m/s, {sign(best)}; {sign(second)}."
    )


def markdown_lines(study: dict, image) -> list[str]:
    """docs/results.md's section on the residual; ``image(name, caption)`` links a figure."""
    base = study["baseline"]
    percent = [100 * b["d_cadence"] / b["paper_cadence"] for b in base]
    return [
        "### The residual: what could close it (`rollerwalk/report/table1_residual.py`)",
        "",
        "At a fixed mean speed v, step length = v / cadence, so each row's residual is one "
        f"number: our cadence is {_triple([b['d_cadence'] for b in base], '+.4f')} steps/s "
        f"({_triple(percent, '+.2f')} %) off the printed one. The paper prints two decimals, "
        f"so a change closes a row when cadence and step length both lie within "
        f"{study['rounding']:g} of the printed values (its *rounding window*). Each hypothesis "
        "below changes one thing; its gaits are followed from each row's printed gait by "
        "pseudo-arclength continuation in what it changes (docs/continuation.md), the value "
        "giving the printed cadence is a root along that branch, landed on exactly, and the "
        "one value for all three rows minimises the rounding-normalised squared misfit of "
        "cadence and step length over them (data: `figures/table1_residual.json`).",
        "",
        *_fit_rows(study),
        "",
        *_verdicts(study),
        "",
        "Each hypothesis's signature on the measures the paper's force figures show (Figs. 3, "
        "4, 6 and 7), at its fit, less our printed gait's (slow / preferred / fast):",
        "",
        *_signature_rows(study),
        "",
        "The paper's figure data are not available to us (its text only), so these "
        "signatures are predictions to read against Figs. 3-7, not comparisons made here.",
        "",
        image(NAME, "Table 1's residual along each row's branch, one panel per hypothesis"),
        "",
        image(
            f"{NAME}_forces",
            "The preferred row's stance forces at the printed model and at each hypothesis's fit",
        ),
    ]


def fit_gaits(study: dict, row_index: int = 1) -> list[tuple[str, object]]:
    """(label, gait) of one Table 1 row (default the preferred) at the printed model and at
    each hypothesis's fit (the shared value, else the row's own), each a plain ``solve`` at
    the fitted parameter (sampled at the study's DT_OUT)."""
    row = paper.TABLE1[row_index]
    printed = study_module.printed_gait(row)
    gaits = [("printed", solve(printed.params, row.speed, dt_out=study_module.DT_OUT))]
    for h, data in zip(study_module.HYPOTHESES, study["hypotheses"]):
        fit = data["rows"][row_index]["fit"]
        value = data["shared_fit"]["value"] if h.shared else fit and fit["value"]
        if value is None:
            continue
        params = replace(printed.params, **{h.parameter: h.to_parameter(row, value)})
        gait = solve(params, row.speed, dt_out=study_module.DT_OUT)
        if gait.converged:
            gaits.append((f"{h.label}: {h.symbol} = {value:.4g}", gait))
    return gaits


def force_figure(study: dict, out: Path) -> None:
    """OUT/table1_residual_forces.png: Fy and Fx (BW) over % stance of the preferred row at
    the printed model and at each hypothesis's fit: what Figs. 6 and 7 would have to show."""
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), constrained_layout=True)
    for label, gait in fit_gaits(study):
        stance = gait.stance()
        bw = gait.params.body_weight
        style = dict(color="k", lw=2.0) if label == "printed" else dict(lw=1.0)
        axes[0].plot(stance["percent"], stance["fy"] / bw, label=label, **style)
        axes[1].plot(stance["percent"], stance["fx"] / bw, **style)
    axes[0].set(xlabel="% stance", ylabel="vertical GRF Fy (BW)")
    axes[1].set(xlabel="% stance", ylabel="fore-aft GRF Fx (BW)")
    axes[0].legend(fontsize=7)
    fig.suptitle(
        f"{paper.PREFERRED.speed} m/s, K = {paper.PREFERRED.stiffness:g} N/m, Theta = "
        f"{paper.PREFERRED.angle} deg: the stance forces at each hypothesis's fit",
        fontsize=10,
    )
    fig.savefig(out / f"{NAME}_forces.png", dpi=110)
    plt.close(fig)


def main(argv=None) -> int:
    """Compute the study, write its JSON and figure into OUT (default figures) and print
    the section."""
    args = sys.argv[1:] if argv is None else argv
    if len(args) > 1:
        print("usage: python -m rollerwalk.report.table1_residual_doc [OUT]", file=sys.stderr)
        return 2
    out = Path(args[0] if args else "figures")
    if not out.is_dir():
        print(f"error: {out} is not a folder", file=sys.stderr)
        return 2
    study = study_module.residual_study()
    study_module.write_json(study, out / f"{NAME}.json")
    figure(study, out)
    force_figure(study, out)
    print("\n".join(markdown_lines(study, lambda name, caption: f"![{caption}]({name}.png)")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
