"""The explorer's page: Panel (on a Bokeh server) around :mod:`rollerwalk.explore.view`.

Why Panel: it is the HoloViz web-app library of the scientific Python stack, serves live Bokeh
plots from a Python process (each slider move re-solves on the server in a few milliseconds
and only the changed data goes to the browser), syncs widgets with the URL, and has file
downloads and progress indicators built in.

Each browser session gets its own :class:`Explorer`.  Inputs are number boxes (the source of
truth, kept in the URL) with sliders beside them; a change is validated, then solved after a
short debounce, so a burst of slider moves solves only the last one.  The (K, Theta) map is
computed in a background thread with a progress bar and cached across sessions.
"""

from __future__ import annotations

import io
import threading
from functools import partial
from pathlib import Path

import numpy as np
import panel as pn
from bokeh.events import Tap
from bokeh.models import ColumnDataSource, LinearColorMapper, Range1d
from bokeh.palettes import RdBu11
from bokeh.plotting import figure

from ..model.parameters import ParameterError
from .view import INPUTS, NUMBERS, check_inputs, describe_stability, gait_view, stability_map

#: A change is solved this long after the last one (ms): a burst of moves solves only the last.
DEBOUNCE_MS = 60
#: Stick-figure animation period (ms).
ANIMATION_MS = 50
#: (K, Theta) maps kept across sessions, keyed by the other inputs and the gait kind.
MAP_CACHE: dict[tuple, dict] = {}
MAP_CACHE_SIZE = 32
_MAP_LOCK = threading.Lock()
PLOT = dict(height=260, sizing_mode="stretch_width", toolbar_location="above")
#: The stick figure's plot area (px): its ranges keep these proportions.
STICK_FRAME = (900, 300)


def _map_key(values: dict, kind: str) -> tuple:
    return (kind, *(round(values[k], 9) for k in INPUTS if k not in ("stiffness", "angle")))


class Explorer:
    """One session's page.  ``human``: a rollerwalk GaitData shown beside the model's forces."""

    def __init__(self, human=None):
        self.human = human
        self.doc = pn.state.curdoc
        self._generation = 0
        self._syncing = False
        self._map_shown = None
        self._map_running = None
        self._frame = 0
        self.view = None
        self.inputs = {
            name: pn.widgets.FloatInput(
                label=f"{label} ({unit})", value=default, step=step, width=160, css_classes=[name]
            )
            for name, (label, unit, default, _, _, step) in INPUTS.items()
        }
        self.sliders = {
            name: pn.widgets.FloatSlider(
                label=label,
                start=start,
                end=end,
                step=step,
                value=min(max(default, start), end),
                show_value=False,
                sizing_mode="stretch_width",
                css_classes=[f"{name}-slider"],
            )
            for name, (label, _, default, start, end, step) in INPUTS.items()
        }
        self.kind = pn.widgets.RadioButtonGroup(label="gait", options=["walk", "run"], value="walk")
        self.message = pn.pane.HTML("", visible=False)
        self.status = pn.pane.HTML("", sizing_mode="stretch_width")
        self.numbers = pn.pane.HTML("", sizing_mode="stretch_width")
        self.verdict = pn.pane.HTML("")
        self.map_progress = pn.indicators.Progress(value=0, max=100, visible=False, width=300)
        self.map_note = pn.pane.HTML("")
        self._sources()
        self._figures()
        self.downloads = pn.Row(
            pn.widgets.FileDownload(callback=self._csv, filename="gait.csv", label="gait CSV"),
            pn.widgets.FileDownload(callback=self._json, filename="gait.json", label="gait JSON"),
            pn.widgets.FileDownload(callback=self._png, filename="gait.png", label="figure PNG"),
        )
        for name in INPUTS:
            self.inputs[name].param.watch(self._on_input, "value")
            self.sliders[name].param.watch(partial(self._on_slider, name), "value")
        self.kind.param.watch(self._on_input, "value")
        if pn.state.location is not None:
            for name, widget in self.inputs.items():
                pn.state.location.sync(widget, {"value": name})
            pn.state.location.sync(self.kind, {"value": "gait"})

    # ----- data sources and figures -----
    def _sources(self):
        empty = dict(percent=[], fx=[], fy=[], cop=[])
        self.stance_source = ColumnDataSource(empty)
        self.human_source = ColumnDataSource(self._human_data())
        self.energy_source = ColumnDataSource(
            dict(t=[], kinetic=[], spring=[], gravitational=[], total=[])
        )
        self.multiplier_source = ColumnDataSource(dict(re=[], im=[]))
        self.stick_source = ColumnDataSource(
            dict(x=[], y=[], limb1_x=[], limb1_y=[], limb2_x=[], limb2_y=[], r=[])
        )
        self.map_source = ColumnDataSource(dict(K=[], angle=[], value=[], width=[], height=[]))
        self.point_source = ColumnDataSource(dict(K=[], angle=[]))

    def _human_data(self) -> dict:
        h = self.human
        if h is None:
            return dict(percent=[], fx=[], fx_lo=[], fx_hi=[], fy=[], fy_lo=[], fy_hi=[])
        return dict(
            percent=h.percent,
            fx=h.fx_mean,
            fx_lo=h.fx_mean - h.fx_sd,
            fx_hi=h.fx_mean + h.fx_sd,
            fy=h.fy_mean,
            fy_lo=h.fy_mean - h.fy_sd,
            fy_hi=h.fy_mean + h.fy_sd,
        )

    def _figures(self):
        human_label = (
            "human" if self.human is None else f"human ({Path(self.human.source).parent.name})"
        )
        self.fy_figure = figure(title="vertical ground reaction", **PLOT)
        self.fx_figure = figure(title="fore-aft ground reaction", **PLOT)
        for fig, comp in ((self.fy_figure, "fy"), (self.fx_figure, "fx")):
            if self.human is not None:
                fig.varea(
                    "percent", f"{comp}_lo", f"{comp}_hi", source=self.human_source, alpha=0.2
                )
                fig.line(
                    "percent",
                    comp,
                    source=self.human_source,
                    color="grey",
                    legend_label=human_label,
                )
            fig.line("percent", comp, source=self.stance_source, line_width=2, legend_label="model")
            fig.xaxis.axis_label = "% stance"
            fig.legend.location = "bottom_center" if comp == "fy" else "top_left"
        self.fy_figure.yaxis.axis_label = "Fy (BW)"
        self.fx_figure.yaxis.axis_label = "Fx (BW)"
        self.cop_figure = figure(title="centre of pressure", **PLOT)
        self.cop_figure.line("percent", "cop", source=self.stance_source, line_width=2)
        self.cop_figure.xaxis.axis_label = "% stance"
        self.cop_figure.yaxis.axis_label = "COP from roller origin (m)"
        self.energy_figure = figure(title="energy over a half cycle (change from t = 0)", **PLOT)
        for name, colour in (
            ("kinetic", "firebrick"),
            ("spring", "purple"),
            ("gravitational", "saddlebrown"),
            ("total", "black"),
        ):
            self.energy_figure.line(
                "t", name, source=self.energy_source, color=colour, legend_label=name
            )
        self.energy_figure.xaxis.axis_label = "time (s)"
        self.energy_figure.yaxis.axis_label = "J"
        self.energy_figure.legend.location = "bottom_left"
        self.floquet_figure = figure(
            title="Floquet multipliers", height=260, width=280, match_aspect=True
        )
        angle = np.linspace(0, 2 * np.pi, 200)
        self.floquet_figure.line(np.cos(angle), np.sin(angle), color="grey")
        self.floquet_figure.scatter("re", "im", source=self.multiplier_source, size=9)
        self.floquet_figure.xaxis.axis_label = "Re"
        self.floquet_figure.yaxis.axis_label = "Im"
        # fixed frame and ranges in its proportions: 1 m is as long across as it is high
        self.stick_figure = figure(
            title="one stride",
            frame_width=STICK_FRAME[0],
            frame_height=STICK_FRAME[1],
            x_range=Range1d(-1.0, 1.0),
            y_range=Range1d(-0.1, 1.3),
        )
        self.stick_figure.line([-5, 10], [0, 0], color="black")
        for limb, colour in (("limb1", "royalblue"), ("limb2", "darkorange")):
            self.stick_figure.segment(
                f"{limb}_x",
                f"{limb}_y",
                "x",
                "y",
                source=self.stick_source,
                color=colour,
                line_width=3,
            )
            self.stick_figure.circle(
                f"{limb}_x",
                f"{limb}_y",
                radius="r",
                source=self.stick_source,
                fill_alpha=0.2,
                color=colour,
            )
        self.stick_figure.scatter("x", "y", source=self.stick_source, size=16, color="black")
        # log10 |largest non-trivial multiplier|: blue below 0 (stable), red above
        mapper = LinearColorMapper(
            palette=list(reversed(RdBu11)), low=-0.5, high=0.5, nan_color="white"
        )
        self.map_figure = figure(
            title="(K, Theta) map: blue stable, red unstable, white no limit cycle (click to pick)",
            height=300,
            sizing_mode="stretch_width",
            tools="tap",
            css_classes=["map-figure"],
        )
        self.map_figure.rect(
            "K",
            "angle",
            "width",
            "height",
            source=self.map_source,
            fill_color={"field": "value", "transform": mapper},
            line_color=None,
        )
        self.map_figure.scatter(
            "K", "angle", source=self.point_source, size=14, marker="star", color="black"
        )
        self.map_figure.xaxis.axis_label = "K (N/m)"
        self.map_figure.yaxis.axis_label = "Theta (deg)"
        self.map_figure.on_event(Tap, self._on_map_tap)

    # ----- page -----
    def page(self):
        rows = [
            pn.Row(self.inputs[name], self.sliders[name], sizing_mode="stretch_width")
            for name in INPUTS
        ]
        controls = pn.Column(
            "### Parameters", self.kind, *rows, self.message, self.downloads, width=480
        )
        results = pn.Column(
            self.status,
            pn.Row(self.numbers, pn.Column(self.verdict, pn.pane.Bokeh(self.floquet_figure))),
            sizing_mode="stretch_width",
        )
        plots = pn.GridBox(
            pn.pane.Bokeh(self.fy_figure),
            pn.pane.Bokeh(self.fx_figure),
            pn.pane.Bokeh(self.cop_figure),
            pn.pane.Bokeh(self.energy_figure),
            ncols=2,
            sizing_mode="stretch_width",
        )
        map_column = pn.Column(
            pn.Row(self.map_progress, self.map_note),
            pn.pane.Bokeh(self.map_figure),
            sizing_mode="stretch_width",
        )
        self.doc.add_periodic_callback(self._animate, ANIMATION_MS)
        self._schedule()
        return pn.template.BootstrapTemplate(
            title="rollerwalk explorer: the roller-foot spring-mass model",
            sidebar=[controls],
            main=[results, pn.pane.Bokeh(self.stick_figure), plots, map_column],
            sidebar_width=500,
        )

    # ----- inputs -----
    def values(self) -> dict:
        return {name: widget.value for name, widget in self.inputs.items()}

    def _on_slider(self, name, event):
        if self._syncing:
            return
        self.inputs[name].value = event.new

    def _on_input(self, _event):
        try:
            check_inputs(self.values(), self.kind.value)
        except (ParameterError, TypeError) as error:
            self._refuse(error)
            return
        self.message.visible = False
        self._syncing = True
        try:
            for name, widget in self.inputs.items():
                slider = self.sliders[name]
                slider.value = min(max(widget.value, slider.start), slider.end)
        finally:
            self._syncing = False
        self._schedule()

    def _refuse(self, error):
        self.message.object = (
            f'<div id="message" style="color:#900;background:#fdd;padding:6px">refused: {error}'
            "</div>"
        )
        self.message.visible = True

    def _schedule(self):
        self._generation += 1
        self.doc.add_timeout_callback(partial(self._solve_if_latest, self._generation), DEBOUNCE_MS)

    def _solve_if_latest(self, generation):
        if generation == self._generation:
            self.update()

    # ----- solving and drawing -----
    def update(self):
        """Solve the current inputs and redraw (a missing limit cycle shows its reason)."""
        values, kind = self.values(), self.kind.value
        try:
            view = gait_view(values, kind)
        except ParameterError as error:
            self._refuse(error)
            return
        self.view = view
        if not view.converged:
            self.status.object = (
                f'<p id="status" style="color:#b00">No limit cycle: {view.reason}</p>'
            )
            self.numbers.object = ""
            self.verdict.object = ""
            for source in (self.stance_source, self.energy_source, self.multiplier_source):
                source.data = {key: [] for key in source.data}
            self.stick_source.data = {key: [] for key in self.stick_source.data}
        else:
            self._draw(view, kind)
        self.point_source.data = dict(K=[values["stiffness"]], angle=[values["angle"]])
        self._request_map(values, kind)

    def _draw(self, view, kind):
        gait = view.gait
        self.status.object = (
            f'<p id="status">{kind} at {gait.speed:.4g} m/s: {view.result["variant"]} model, '
            f"touchdown angle {gait.touchdown_angle:.4g} deg</p>"
        )
        rows = "".join(
            f'<tr><td>{label}</td><td id="{name}" style="text-align:right">'
            f"{view.numbers[name]:.6g}</td><td>{unit}</td></tr>"
            for name, (label, unit) in NUMBERS.items()
        )
        self.numbers.object = f'<table id="numbers">{rows}</table>'
        self.verdict.object = f'<p id="verdict">{describe_stability(view.multipliers)}</p>'
        self.stance_source.data = view.stance
        energy = view.energy
        self.energy_source.data = {
            key: (values if key == "t" else values - values[0]) for key, values in energy.items()
        }
        self.multiplier_source.data = dict(
            re=view.multipliers.real.tolist(), im=view.multipliers.imag.tolist()
        )
        frames = view.frames
        top = float(np.max(frames["y"])) + 0.25
        self.stick_figure.y_range.start, self.stick_figure.y_range.end = -0.1, top
        span = (top + 0.1) * STICK_FRAME[0] / STICK_FRAME[1]
        centre = 0.5 * (float(np.min(frames["limb1_x"])) + float(np.max(frames["limb2_x"])))
        self.stick_figure.x_range.start = centre - span / 2
        self.stick_figure.x_range.end = centre + span / 2
        self._frame = 0
        self._animate()

    def _animate(self):
        view = self.view
        if view is None or not view.converged:
            return
        frames = view.frames
        k = self._frame % len(frames["x"])
        self._frame += 1
        self.stick_source.data = {
            **{key: [float(frames[key][k])] for key in frames if key != "radius"},
            "r": [frames["radius"]],
        }

    # ----- the (K, Theta) map -----
    def _request_map(self, values, kind):
        key = _map_key(values, kind)
        with _MAP_LOCK:
            cached = MAP_CACHE.get(key)
        if cached is not None:
            self._show_map(key, cached)
            return
        if self._map_running is not None:
            return  # the running computation requests the latest key when it ends
        self._map_running = key
        self.map_progress.visible = True
        self.map_progress.value = 0
        self.map_note.object = '<span id="map_note">computing the (K, Theta) map...</span>'
        threading.Thread(
            target=self._compute_map, args=(key, dict(values), kind), daemon=True
        ).start()

    def _compute_map(self, key, values, kind):
        def progress(done, total):
            self._next_tick(partial(setattr, self.map_progress, "value", int(100 * done / total)))

        try:
            result = stability_map(values, kind, progress)
        except Exception as error:
            note = f'<span id="map_note">map failed: {error}</span>'
            self._next_tick(partial(setattr, self.map_note, "object", note))
            self._map_running = None
            return
        with _MAP_LOCK:
            if len(MAP_CACHE) >= MAP_CACHE_SIZE:
                MAP_CACHE.pop(next(iter(MAP_CACHE)))
            MAP_CACHE[key] = result
        self._next_tick(partial(self._map_done, key, result))

    def _next_tick(self, callback):
        """Run ``callback`` in the session's thread; a closed session (browser gone) drops it."""
        try:
            self.doc.add_next_tick_callback(callback)
        except Exception:
            pass

    def _map_done(self, key, result):
        self._map_running = None
        self.map_progress.visible = False
        self._show_map(key, result)
        latest = _map_key(self.values(), self.kind.value)
        if latest != key:
            self._request_map(self.values(), self.kind.value)

    def _show_map(self, key, result):
        if self._map_shown == key:
            return
        self._map_shown = key
        K, angle = np.meshgrid(result["stiffness"], result["angle"])
        with np.errstate(divide="ignore", invalid="ignore"):
            value = np.log10(result["largest"])
        found = np.isfinite(value).sum()
        self.map_source.data = dict(
            K=K.ravel(),
            angle=angle.ravel(),
            value=value.ravel(),
            width=np.full(K.size, np.diff(result["stiffness"])[0]),
            height=np.full(K.size, np.diff(result["angle"])[0]),
        )
        self.map_note.object = (
            f'<span id="map_note">{found} limit cycles of {value.size} points</span>'
        )

    def _on_map_tap(self, event):
        if event.x is None or event.y is None:
            return
        self.inputs["stiffness"].value = float(round(event.x / 250.0) * 250.0)
        self.inputs["angle"].value = float(round(event.y, 2))

    # ----- downloads -----
    def _gait(self):
        if self.view is None or not self.view.converged:
            raise ValueError("no limit cycle to download")
        return self.view.gait

    def _csv(self):
        buffer = io.StringIO()
        self._gait().half.trajectory.to_csv(buffer)
        buffer.seek(0)
        return buffer

    def _json(self):
        from ..cli.common import strict_json

        return io.StringIO(strict_json(self.view.result) + "\n")

    def _png(self):
        from ..report.plotting import gait_figure, plt

        figure_ = gait_figure(self._gait())
        buffer = io.BytesIO()
        figure_.savefig(buffer, format="png", dpi=120)
        plt.close(figure_)
        buffer.seek(0)
        return buffer


def build_page(human=None):
    """A new session's page (what the server calls per browser connection)."""
    return Explorer(human).page()
