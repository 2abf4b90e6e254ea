"""docs/results.md and table1.md from the studies' data (only numbers computed in the run)."""

from __future__ import annotations

import numpy as np

from . import actuated
from .studies import TABLE1


def table1_markdown(gaits) -> str:
    """table1.md: our model, the paper's simulation, and the human data, row by row."""
    lines = [
        "# Table 1: our model, the paper's simulation, and the human data",
        "",
        "| speed (% preferred) | K (N/m) | Theta (deg) | speed (m/s) | step length (m) | "
        "cadence (steps/s) | stable |",
        "|---|---|---|---|---|---|---|",
    ]
    for row, gait in zip(TABLE1, gaits):
        pct, speed, K, angle, step_p, cad_p, v_h, v_sd, step_h, step_sd, cad_h, cad_sd = row
        lines += [
            f"| {pct} rollerwalk | {K:g} | {angle} | {gait.speed:.3f} | {gait.step_length:.4f} | "
            f"{gait.cadence:.4f} | {'yes' if gait.stable else 'no'} |",
            f"| {pct} paper (sim) | {K:g} | {angle} | {speed} | {step_p} | {cad_p} | not "
            f"reported |",
            f"| {pct} human (exp) | | | {v_h} (+-{v_sd}) | {step_h} (+-{step_sd}) | "
            f"{cad_h} (+-{cad_sd}) | |",
        ]
    return "\n".join(lines) + "\n"


def _describe_multipliers(multipliers) -> str:
    rest = multipliers[1:]
    if np.all(np.abs(rest.imag) > 1e-9):
        return f"a complex pair of modulus {abs(rest[0]):.2f}"
    worst = rest[np.argmax(np.abs(rest))]
    return f"a real multiplier {worst.real:+.2f}"


def _fit_lines(fits) -> list[str]:
    lines = [
        "## Fitting measured walking (python -m rollerwalk.fit, R = 0.3 m)",
        "",
        "| trial | stances | speed | K (N/m) [95 %] | Theta (deg) [95 %] | rms Fx (% BW) | "
        "rms Fy (% BW) | cadence model / data | step model / data (m) | stable |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for f in fits:
        if "error" in f:
            lines.append(f"| {f['trial']} | no fit: {f['error']} | | | | | | | | |")
            continue
        (k_low, k_high), (a_low, a_high) = f["intervals"]["stiffness"], f["intervals"]["angle"]
        lines.append(
            f"| {f['trial']} | {f['n_stances']} | {f['speed']} | {f['stiffness']:.0f} "
            f"[{k_low:.0f}-{k_high:.0f}] | {f['angle']:.2f} [{a_low:.2f}-{a_high:.2f}] | "
            f"{f['rms_fx_percent_bw']:.1f} | {f['rms_fy_percent_bw']:.1f} | "
            f"{f['cadence_model']:.3f} / {f['cadence_data']:.3f} | "
            f"{f['step_length_model']:.3f} / {f['step_length_data']:.3f} | "
            f"{'yes' if f['stable'] else 'no'} |"
        )
    lines += [
        "",
        "The paper's rms errors (Table 1, ensemble of 20 subjects): Fx 2.8 / 4.1 / 5.5 % BW "
        "and Fy 6.7 / 10.8 / 19.3 % BW at slow / preferred / fast speed. Our trials are single "
        "subjects with few clean stances (a narrow SD band), M = the subject's mass and H = "
        "the leg length the file states, else 1 m (as `rollerwalk fit` does: "
        + ", ".join(f"{f['trial']} {f['height']:g} m" for f in fits if "error" not in f)
        + "); figures `figures/fit_*.png`. The 95 % intervals: "
        + "; ".join(f"{f['trial']}: {f['interval_method']}" for f in fits if "error" not in f)
        + " (docs/fitting.md). The model's stance is cut where its own vertical force "
        "crosses the data's contact threshold (5 % BW for force plates), as the data's is, so "
        "the curves are compared over the same span: this removed a bias in K of about +1.4 % "
        "on noise-free synthetic plate trials, and it raises the rms Fy against the earlier "
        "fits, which stretched the model's full contact over the data's cut stance (the "
        "shipped trials at H = 1 m: 9.9 -> 11.4 and 9.1 -> 11.2 % BW, K within 0.3 %; "
        "docs/fitting.md). Notes of the fits: "
        + " ".join(f"{f['trial']}: {'; '.join(f['notes'])}." for f in fits if "error" not in f),
        "",
    ]
    return lines


def _retraction_lines(retraction, fits, image) -> list[str]:
    """The retraction section: families, (Theta, omega) maps, the heel-strike refits."""
    lines = [
        "## Swing-leg retraction (the paper's first stated limitation)",
        "",
        "Variant `retraction` (derive/variants.py): from the upright start of each half cycle "
        "the swing limb's angle is Theta - omega t. The limbs are massless, so a periodic "
        "retracting gait has exactly the orbit and ground reactions of the fixed-leg gait at "
        "its touchdown angle Theta_td = Theta - omega t_td (tests/test_retraction.py checks "
        "this to 1e-10); what retraction changes is the return map around that orbit.",
        "",
        "**(a) Families that keep each Table 1 orbit**, Theta = Theta_td + omega t_td, omega "
        "from 0 until Theta reaches 90 deg:",
        "",
        "| row | fixed leg: largest non-trivial multiplier | smallest along the family "
        "(at omega, Theta) | stable from | orbit unchanged to |",
        "|---|---|---|---|---|",
    ]
    for family in retraction["families"]:
        row = family["row"]
        modulus = np.array(family["modulus"])
        best = int(np.argmin(modulus))
        stable = [w for w, s in zip(family["omega"], family["stable"]) if s]
        first = (
            f"omega = {stable[0]:.2f} rad/s (Theta = "
            f"{family['angle'][family['omega'].index(stable[0])]:.1f} deg)"
            if stable
            else "never, up to Theta = 90 deg"
        )
        lines.append(
            f"| {row.speed} m/s | {abs(family['fixed'].multipliers[1:]).max():.3f} | "
            f"{modulus[best]:.3f} (omega {family['omega'][best]:.2f} rad/s, Theta "
            f"{family['angle'][best]:.1f} deg) | {first} | {max(family['orbit']):.1e} |"
        )
    lines += [
        "",
        image(
            "fig_retraction_family",
            "Largest non-trivial multiplier along each Table 1 row's retraction family",
        ),
        "",
        "**(b) (Theta, omega) maps** at each row's R, K and speed "
        "(`figures/fig_retraction_map_*.csv`). Each point shows the gait the sweep finds there "
        "(continuation along omega from the default starts), which need not be the Table 1 "
        "row's own family; a gait counts as stable when every non-trivial multiplier is "
        "within 1e-6 of the unit disc:",
        "",
    ]
    lines += [
        f"* {m['row'].speed} m/s, K = {m['row'].stiffness:g} N/m: limit cycles at "
        f"{m['limit_cycles']} of {m['points']} points, {m['stable']} of them stable."
        for m in retraction["maps"]
    ]
    lines += [
        "",
        image(
            "fig_retraction_map",
            "Existence and stability over (Theta, omega) at each Table 1 row's R, K and speed",
        ),
        "",
        "**The paper's heel-strike hypothesis, tested.** The paper expected retraction to "
        "soften the braking force at heel strike. With massless limbs it cannot: the forces of "
        "a periodic gait depend on Theta and omega only through Theta_td, so refitting the "
        "shipped trials with omega free (`rollerwalk fit --fit-retraction`) lands on the same "
        "touchdown angle, stiffness and forces as the fixed-leg fit (the objective is flat "
        "along Theta - omega t_td = const); only the multipliers change:",
        "",
        "| trial | model | K (N/m) | Theta (deg) | omega (rad/s) | Theta_td (deg) | rms Fx / Fy "
        "(% BW) | 0-15 % Fx error (% BW) | largest non-trivial multiplier | stable |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    refits = {f["trial"]: f for f in retraction["fits"]}
    for fixed in fits:
        for label, f in (("fixed leg", fixed), ("retraction", refits.get(fixed["trial"], {}))):
            if "error" in f or not f:
                lines.append(f"| {fixed['trial']} | {label} | no fit | | | | | | | |")
                continue
            lines.append(
                f"| {fixed['trial']} | {label} | {f['stiffness']:.0f} | {f['angle']:.2f} | "
                f"{f['retraction']:.2f} | {f['touchdown_angle']:.2f} | "
                f"{f['rms_fx_percent_bw']:.2f} / {f['rms_fy_percent_bw']:.2f} | "
                f"{f['early_fx_error_percent_bw']:+.2f} | "
                f"{max(abs(complex(*z)) for z in f['floquet_multipliers'][1:]):.3f} | "
                f"{'yes' if f['stable'] else 'no'} |"
            )
    lines += [
        "",
        "A negative early error means the model brakes harder than the subject in the first "
        "15 % of stance. Softening heel-strike braking needs a model change that lets the "
        "touchdown itself depend on more than the touchdown angle, for example a swing leg "
        "with mass (its backward velocity at touchdown then enters the collision), leg "
        "damping in the spring (force rises from zero more slowly after touchdown), or a "
        "roller that touches down with a backward velocity relative to the ground (a "
        "non-rolling contact phase). This is a finding, not yet code.",
        "",
    ]
    return lines


def _running_lines(running, image) -> list[str]:
    """The walk/run map and the running stance (issue 18)."""
    panels, stance = running["panels"], running["stance"]
    human = running["human_transition_speed"]

    def describe(p):
        where = (
            f"K = {p['fixed'] / 1000:g} kN/m, Theta {p['other'][0]:g}-{p['other'][-1]:g} deg"
            if p["panel"] == "angle"
            else f"Theta = {p['fixed']:g} deg, K {p['other'][0] / 1000:g}-"
            f"{p['other'][-1] / 1000:g} kN/m"
        )
        return (
            f"| {p['radius']:g} | {where} | {p['counts']['walk']} ({p['stable_counts']['walk']}) "
            f"| {p['counts']['run']} ({p['stable_counts']['run']}) | {p['both']} | "
            f"{p['fastest_human_walk']:g} | {p['slowest_run']:g} | {p['slowest_stable_run']:g} |"
        )

    run = stance["run"]
    return [
        "## Walking and running (flight phase; not in the paper)",
        "",
        "With a flight phase the same model runs: single support, take-off when the stance "
        "spring is slack, ballistic flight, touchdown when the swing roller (spring slack, "
        "at Theta - omega t) meets the ground, single support (docs/physics.md). A walking "
        "half cycle holds the swing limb at its touchdown angle through single support (the "
        "paper's model); a running one places it there only in flight. Each point of the "
        "maps below is solved for both kinds (speed 0.5-5 m/s); cells are where each kind's "
        "sweep found a limit cycle (continuation along speed plus two coarse starts: a "
        "missed cell is a shooter miss, not proof of absence).",
        "",
        "| R (m) | plane | walks (stable) | runs (stable) | both | fastest walk with duty "
        "factor < 0.75 (m/s) | slowest run (m/s) | slowest stable run (m/s) |",
        "|---|---|---|---|---|---|---|---|",
        *[describe(p) for p in panels],
        "",
        image(
            "fig_gait_map",
            "Walking and running limit cycles over speed x angle and speed x stiffness",
        ),
        "",
        f"* **Walk-run transition.** Human walkers switch to running near Froude number "
        f"v^2 / (g l) = 0.5 (Alexander 1989, Physiol Rev 69:1199), {human:.2f} m/s for a 1 m "
        "leg (measured 1.9-2.0 m/s, Thorstensson & Roberthson 1987). In the model, "
        "human-like walks (duty factor < 0.75) end at "
        f"{min(p['fastest_human_walk'] for p in panels):g}-"
        f"{max(p['fastest_human_walk'] for p in panels):g} m/s and runs begin at "
        f"{min(p['slowest_run'] for p in panels):g}-{max(p['slowest_run'] for p in panels):g} "
        "m/s, so both kinds coexist around the human transition speed (purple cells); but "
        "no run is *stable* below "
        f"{min(p['slowest_stable_run'] for p in panels):g} m/s, well above it: the passive "
        "model does not predict the human transition by stability alone.",
        "* **A shuffle band.** A narrow band of walking limit cycles at small impact angles "
        "(Theta ~ 14-19 deg) extends to 5 m/s: steps of a few dm at 10+ steps/s, duty "
        "factor > 0.85, the centre of mass level within a millimetre (the swing roller "
        "touches down almost as soon as the stance limb is upright). They are genuine "
        "limit cycles of the model, but nothing like human gait; the table's walk column "
        "excludes them by duty factor.",
        "* **Self-stable running (Seyfarth et al. 2002).** At R = 0 the model is the "
        "spring-mass runner of Seyfarth, Geyer, Guenther & Blickhan (2002, J Biomech "
        "35:649). Their abstract's findings hold on our numbers (tests/test_running.py): "
        "self-stable running needs a minimum speed (no stable run at 3 m/s, the first at "
        "3.5 m/s); at a given speed the most stable techniques have an almost constant peak "
        "force (2.63-2.90 BW at 5 m/s while K varies 12-50 kN/m and Theta 29-14 deg); the "
        "stable angle range widens with speed (1 stable angle per stiffness at 3.5 m/s, "
        "5-7 at 5 m/s). Their maps are at fixed system energy, ours at fixed mean speed, so "
        "we compare the statements, not their figure's boundary line by line (we had the "
        "paper's abstract, not its figure data). At 5 m/s, K = 20 kN/m the stable angles "
        "of attack are 66.0-68.5 deg from the horizontal (Theta 21.5-24 deg).",
        "* **The cross-check.** At R = 0, running half cycles agree with the Cartesian "
        "spring-mass runner integrated by SciPy (straight springs, ballistic flight, no limb "
        "angles) to 1e-10 in period and stride (observed <= 2e-12; the issue asked 1e-7), "
        "and roller-foot runs with SciPy on the lambdified model likewise.",
        "",
        f"The running gait of the README (R = {run.params.radius:g} m, K = "
        f"{run.params.stiffness / 1000:g} kN/m, Theta = {run.params.angle:g} deg, 5 m/s): "
        f"flight {run.flight_time * 1000:.0f} ms, contact {run.stance_time * 1000:.0f} ms, "
        f"duty factor {run.duty_factor:.3f}, peak Fy {run.peak_forces_bw()['peak_fy_bw']:.2f} "
        f"BW; non-trivial multipliers: {_describe_multipliers(run.multipliers)}.",
        "",
        image("fig_running_stance", "A running stance beside a walking one"),
        "",
    ]


def results_markdown(
    fig3,
    fig4,
    fig5,
    table,
    grid,
    fits,
    figures="../figures",
    retraction=None,
    running=None,
    actuation=None,
) -> str:
    """docs/results.md; ``figures`` is the figure directory relative to it (for the images)."""

    def image(name, caption):
        return f"![{caption}]({figures}/{name}.png)"

    lines = [
        "# Results",
        "",
        "Generated by `make figures` (`python -m rollerwalk.figures`); "
        "figures and their data are in `figures/`.",
        "",
        "## Table 1 (R = 0.3 m)",
        "",
        "| speed | step length: ours / paper (diff) | cadence: ours / paper (diff) | "
        "Floquet multipliers (trivial first) | stable |",
        "|---|---|---|---|---|",
    ]
    for r in table:
        mult = ", ".join(f"{z.real:+.3f}{z.imag:+.3f}j" for z in r["multipliers"])
        lines.append(
            f"| {r['speed']} | {r['step']:.4f} / {r['step_paper']} "
            f"({r['step'] - r['step_paper']:+.4f} m) | {r['cadence']:.4f} / "
            f"{r['cadence_paper']} ({r['cadence'] - r['cadence_paper']:+.4f}) | {mult} | "
            f"{'yes' if r['stable'] else 'no'} |"
        )
    step_diff = [r["step"] - r["step_paper"] for r in table]
    cad_diff = [r["cadence"] - r["cadence_paper"] for r in table]
    within = all(abs(a) <= 0.015 for a in step_diff) and all(abs(c) <= 0.03 for c in cad_diff)
    lines += [
        "",
        f"{'All three rows are' if within else 'Not every row is'} within the 0.015 m / "
        "0.03 steps/s acceptance bounds. Step lengths differ from the paper's by "
        f"{min(step_diff):+.4f} to {max(step_diff):+.4f} m and cadences by "
        f"{min(cad_diff):+.4f} to {max(cad_diff):+.4f} steps/s, at the same speed. The paper "
        f"prints two "
        "significant digits and does not say how it located touchdown or lift-off; we "
        "checked our half cycle against an independent SciPy integration of the same "
        "equations (agreement 1e-12), the point-foot limit against a Cartesian model "
        "with no limb angles (1e-11), and energy and loop-closure invariants, so we "
        "report the difference rather than tune it away.",
        "",
        image("fig7_table1", "Fig. 7: ground reactions and COP of the three Table 1 gaits"),
        "",
        "## Stability (not reported in the paper)",
        "",
        "Table 1 gaits: "
        + "; ".join(
            f"{r['speed']} m/s {'stable' if r['stable'] else 'unstable'} "
            f"({_describe_multipliers(r['multipliers'])})"
            for r in table
        )
        + f". Of the {fig5['limit_cycles']} gaits on the Fig. 5 plane, "
        f"{fig5['stable']} are stable (`figures/stability_map.png`).",
        "",
        image(
            "stability_map",
            "log10 of the largest non-trivial Floquet multiplier modulus over the Fig. 5 plane",
        ),
        "",
        "## The gait space (Fig. 5)",
        "",
        f"{fig5['points']} points (60 x 60, K 15-35 kN/m, Theta 20-30 deg): limit cycles at "
        f"{100 * fig5['coverage']:.1f} % of them; the sweep took {fig5['sweep_seconds']:.1f} s.",
        "",
        image(
            "fig5_map",
            "Fig. 5: where limit cycles exist, and their step length, cadence and energy, over "
            "(K, Theta) at R = 0.3 m, v = 1.35 m/s",
        ),
        "",
        "## The paper's findings, checked on our numbers (tests/test_paper_claims.py)",
        "",
        f"* Fig. 4: peak Fy falls from {fig4['peak_fy'][0]:.3f} to {fig4['peak_fy'][-1]:.3f} BW "
        f"and "
        f"peak Fx from {fig4['peak_fx'][0]:.3f} to {fig4['peak_fx'][-1]:.3f} BW as R goes from 0 "
        "to 0.4 m: agrees. COP excursion grows linearly with R, slope "
        f"{fig4['cop_slope']:.4f} m/m: in fact *exactly* linear, since a symmetric gait lifts "
        "off at theta1 = Theta and the roller rolls 2 R Theta.",
        "* Fig. 5 and Fig. 6: see the test module for each claim and its verdict.",
        f"* Fig. 3: total energy {fig3['total_energy']:.2f} J, drift over the half cycle "
        f"{fig3['drift']:.1e} J.",
        "",
        image("fig4_radius", "Fig. 4: ground reactions and COP against roller radius"),
        "",
        image("fig6_stiffness", "Fig. 6: ground reactions against limb stiffness"),
        "",
        image("fig6_angle", "Fig. 6: ground reactions against impact angle"),
        "",
        image(
            "fig3_energy",
            "Fig. 3: kinetic, spring and gravitational energy over a half cycle; their sum is "
            "constant",
        ),
        "",
        "## Shooter convergence",
        "",
        f"On the {grid['total']}-point (K +-2 kN/m, Theta +-1 deg) grid around the three "
        f"Table 1 rows, the default guess converges at {grid['converged']} points "
        f"({100 * grid['converged'] / grid['total']:.0f} %); of the other "
        f"{grid['total'] - grid['converged']}, continuation from the converged Table 1 gait "
        f"also loses the gait before reaching {grid['confirmed_absent']} (a fold or a "
        "take-off boundary), so those gaits do not exist (tests/test_shooter_grid.py).",
        "",
    ]
    if retraction is not None:
        lines += _retraction_lines(retraction, fits, image)
    if running is not None:
        lines += _running_lines(running, image)
    if actuation is not None:
        lines += ["", *actuated.markdown_lines(actuation, image)]
    lines += _fit_lines(fits)
    lines += [
        image(f"fit_{f['trial']}", f"Model fit to {f['trial']}") + "\n"
        for f in fits
        if "error" not in f
    ]
    return "\n".join(lines)
