"""The explorer's page: Panel (on a Bokeh server) around :mod:`rollerwalk.explore.view`.

Why Panel: it is the HoloViz web-app library of the scientific Python stack, serves live Bokeh
plots from a Python process (only the changed data goes to the browser), and has file
downloads and progress indicators built in.

Each browser session gets its own :class:`Explorer`.  Inputs are text boxes (parsed by
:func:`.view.parse_number`: a decimal point, never a comma) with sliders beside them; a change
is validated against the inputs' bounds, then solved after a short debounce, so a burst of
slider moves solves only the last one.  Only accepted values reach the URL.  Every solve runs
in a worker process under a wall-time cap (:mod:`.work`): a session has at most one gait and
one map in work, and the server's event loop never waits on a solve.  (K, Theta) maps are
cached across sessions.
"""

from __future__ import annotations

import html
import io
import threading
from functools import partial
from pathlib import Path
from urllib.parse import urlencode

import numpy as np
import panel as pn
from bokeh.events import Tap
from bokeh.models import ColumnDataSource
from bokeh.plotting import figure

from ..model.parameters import ParameterError
from ..solve.json_output import strict_json
from .fit_page import FitSection
from .map_figure import MapFigure
from .stride import StrideFigure
from .view import INPUTS, NUMBERS, check_inputs, describe_stability, gait_view, stability_map
from .work import Lane, WorkerLost, WorkTimeout

#: A change is solved this long after the last one (ms): a burst of moves solves only the last.
DEBOUNCE_MS = 60
#: Wall-time caps (s) of one gait solve and of one (K, Theta) map (713 solves).  Inside the
#: inputs' bounds the slowest solve measured took 1.5 s (of 256 corners, a loaded machine) and
#: the slowest map 16 s.
GAIT_WALL_S = 20.0
MAP_WALL_S = 240.0
#: A map costs at most this many times its page's gait solve (measured 51-139): a map whose
#: estimate is over MAP_WALL_S is not started.
MAP_COST_PER_SOLVE = 150.0
#: Worker processes: gait solves (two, so one session's slow solve does not queue another's),
#: maps (one: a map waits for the one before it, a gait never waits for a map) and uploaded
#: trials' fits (one, started by the first fit: a fit waits for the one before it).
GAIT_WORKERS, MAP_WORKERS, FIT_WORKERS = 2, 1, 1
#: (K, Theta) maps kept across sessions, keyed by the other inputs and the gait kind.
MAP_CACHE: dict[tuple, dict] = {}
MAP_CACHE_SIZE = 32
_MAP_LOCK = threading.Lock()
PLOT = dict(height=260, sizing_mode="stretch_width", toolbar_location="above")
_LANES: dict[str, Lane] = {}


def lanes() -> dict[str, Lane]:
    """The server's worker lanes ("gait", "map", "fit"), created on first use."""
    if not _LANES:
        _LANES.update(gait=Lane(GAIT_WORKERS), map=Lane(MAP_WORKERS), fit=Lane(FIT_WORKERS))
    return _LANES


def start_workers():
    """Start the gait and map workers in the background (the first page then finds them
    warm); the fit worker starts with the first fit."""
    for name in ("gait", "map"):
        lanes()[name].warm()


def stop_workers():
    for lane in _LANES.values():
        lane.close()


def _map_key(values: dict, kind: str) -> tuple:
    return (kind, *(round(values[k], 9) for k in INPUTS if k not in ("stiffness", "angle")))


def _text(value: float) -> str:
    """A number as its box shows it (shortest round trip to 10 digits: 22000, 24.25)."""
    return f"{value:.10g}"


def _describe(values: dict, kind: str) -> str:
    return f"the {kind} at " + ", ".join(
        f"{name} {_text(values[name])} {spec.unit}".rstrip() for name, spec in INPUTS.items()
    )


class _Page(pn.template.BootstrapTemplate):
    """The page's template, attached to its session's document with one recomputation of the
    document's models: Bokeh recomputes them after each root it adds (a dozen here), which took
    0.5 s of a 1.9 s page build (measured), unless the document is frozen."""

    def server_doc(self, doc=None, title=None, location=True):
        doc = doc or pn.state.curdoc
        with doc.models.freeze():
            return super().server_doc(doc, title, location)


class Explorer:
    """One session's page.  ``human``: a rollerwalk GaitData shown beside the model's
    walking forces; ``atlas``: an opened atlas whose planes the map shows where it has one."""

    def __init__(self, human=None, atlas=None):
        self.human, self.atlas = human, atlas
        self.doc = pn.state.curdoc
        self._generation = 0
        self._syncing = False
        self._closed = False
        self._solving = False  # a gait in work; the latest inputs are solved when it returns
        self._map_shown = None
        self._map_running = None
        self._map_failed = None
        self.view = None
        self.accepted = {name: spec.default for name, spec in INPUTS.items()}
        self.accepted_kind = "walk"
        self.shown = None  # (values, kind) of the gait on the page
        self.inputs = {
            name: pn.widgets.TextInput(
                label=f"{spec.label} ({spec.unit})".replace(" ()", ""),
                value=_text(spec.default),
                width=150,
                css_classes=[name],
            )
            for name, spec in INPUTS.items()
        }
        self.sliders = {
            name: pn.widgets.FloatSlider(
                label=spec.label,
                start=spec.start,
                end=spec.end,
                step=spec.step,
                value=min(max(spec.default, spec.start), spec.end),
                show_value=False,
                sizing_mode="stretch_width",
                css_classes=[f"{name}-slider"],
            )
            for name, spec in INPUTS.items()
        }
        self.kind = pn.widgets.RadioButtonGroup(label="gait", options=["walk", "run"], value="walk")
        self.message = pn.pane.HTML("", visible=False, sizing_mode="stretch_width")
        self.status = pn.pane.HTML(
            '<p id="status">Building the first gait (the solver is starting)...</p>',
            sizing_mode="stretch_width",
        )
        self.numbers = pn.pane.HTML("", sizing_mode="stretch_width")
        self.verdict = pn.pane.HTML("")
        self.map_progress = pn.indicators.Progress(value=0, max=100, visible=False, width=300)
        self.map_note = pn.pane.HTML("")
        self._sources()
        self._figures()
        self.fit = FitSection(lanes()["fit"], self._refuse, self._accept, self._next_tick)
        self.download_note = pn.pane.HTML("")
        self.download_buttons = [
            pn.widgets.FileDownload(
                callback=callback, filename=filename, label=label, disabled=True
            )
            for callback, filename, label in (
                (self._csv, "gait.csv", "gait CSV"),
                (self._json, "gait.json", "gait JSON"),
                (self._png, "gait.png", "figure PNG"),
            )
        ]
        self._read_url()
        for name in INPUTS:
            self.inputs[name].param.watch(self._on_input, "value")
            self.sliders[name].param.watch(partial(self._on_slider, name), "value")
        self.kind.param.watch(self._on_input, "value")

    # ----- data sources and figures -----
    def _sources(self):
        empty = dict(percent=[], fx=[], fy=[], cop=[])
        self.stance_source = ColumnDataSource(empty)
        self.human_source = ColumnDataSource(self._human_data())
        self.energy_source = ColumnDataSource(
            dict(t=[], kinetic=[], spring=[], gravitational=[], total=[])
        )
        self.multiplier_source = ColumnDataSource(dict(re=[], im=[]))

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

    def human_label(self) -> str:
        """The measured trial's legend: subject (its folder), speed and source file."""
        h = self.human
        source = Path(h.source)
        return (
            f"measured walk: {source.parent.name or 'subject'}, {h.speed:.3g} m/s, "
            f"{h.n_stances} stances ({source.name})"
        )

    def _figures(self):
        self.fy_figure = figure(title="vertical ground reaction", **PLOT)
        self.fx_figure = figure(title="fore-aft ground reaction", **PLOT)
        self.human_renderers = []
        for fig, comp in ((self.fy_figure, "fy"), (self.fx_figure, "fx")):
            if self.human is not None:
                self.human_renderers += [
                    fig.varea(
                        "percent",
                        f"{comp}_lo",
                        f"{comp}_hi",
                        source=self.human_source,
                        alpha=0.2,
                        legend_label=self.human_label(),
                    ),
                    fig.line(
                        "percent",
                        comp,
                        source=self.human_source,
                        color="grey",
                        legend_label=self.human_label(),
                    ),
                ]
            fig.line("percent", comp, source=self.stance_source, line_width=2, legend_label="model")
            fig.xaxis.axis_label = "% stance"
            fig.legend.location = "bottom_center" if comp == "fy" else "top_left"
            fig.legend.label_text_font_size = "9pt"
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
        self.stride = StrideFigure()
        self.map = MapFigure()
        self.map.figure.on_event(Tap, self._on_map_tap)

    # ----- page -----
    def page(self):
        rows = [
            pn.Row(self.inputs[name], self.sliders[name], sizing_mode="stretch_width")
            for name in INPUTS
        ]
        controls = pn.Column(
            "### Parameters",
            self.kind,
            *rows,
            pn.Row(*self.download_buttons),
            self.download_note,
            self.fit.controls(),
            sizing_mode="stretch_width",
        )
        results = pn.Column(
            self.message,
            self.status,
            pn.Row(
                self.numbers,
                pn.Column(self.verdict, pn.pane.Bokeh(self.floquet_figure)),
                sizing_mode="stretch_width",
            ),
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
            pn.pane.Bokeh(self.map.figure, sizing_mode="stretch_width"),
            sizing_mode="stretch_width",
        )
        self.stride.start_on_load(self.doc)
        self.doc.on_session_destroyed(self._on_closed)
        pn.state.onload(self._write_url)  # the browser's URL: only the accepted values
        self._schedule()
        return _Page(
            title="rollerwalk explorer: the roller-foot spring-mass model",
            sidebar=[controls],
            main=[
                results,
                self.fit.results,
                pn.pane.Bokeh(self.stride.layout, sizing_mode="stretch_width"),
                plots,
                map_column,
            ],
            sidebar_width=400,
        )

    def _on_closed(self, _context):
        """The browser is gone: stop drawing (a gait or map in work finishes and is dropped, a
        fit is cancelled)."""
        self._closed = True
        self.fit.cancel()

    # ----- inputs -----
    def _read_url(self):
        """Start from the URL's accepted values; the first bad one is refused (the others are
        used) and the URL is rewritten without it."""
        args = {
            key: values[-1].decode(errors="replace")
            for key, values in (pn.state.session_args or {}).items()
            if values
        }
        errors = []
        kind = args.pop("gait", "walk")
        if kind in ("walk", "run"):
            self.accepted_kind = kind
        else:
            errors.append(f"gait must be walk or run, got {kind!r}")
        for name in INPUTS:
            if name in args:
                try:
                    check_inputs({**self.accepted, name: args[name]}, self.accepted_kind)
                except ParameterError as error:
                    errors.append(str(error))
                else:
                    self.accepted[name] = float(args[name])
        self._syncing = True
        try:
            for name, widget in self.inputs.items():
                widget.value = _text(self.accepted[name])
            self.kind.value = self.accepted_kind
            self._sync_sliders()
        finally:
            self._syncing = False
        if errors:
            self._refuse("; ".join(errors) + " (from the URL)")
        self._write_url()

    def _write_url(self):
        if pn.state.location is None:
            return
        query = {name: _text(value) for name, value in self.accepted.items()}
        pn.state.location.search = "?" + urlencode({**query, "gait": self.accepted_kind})

    def _on_slider(self, name, event):
        if self._syncing:
            return
        self.inputs[name].value = _text(round(event.new, 10))

    def _on_input(self, _event):
        if self._syncing:
            return
        texts = {name: widget.value for name, widget in self.inputs.items()}
        try:
            params, speed = check_inputs(texts, self.kind.value)
        except ParameterError as error:
            self._refuse(error)
            return
        self._accept()
        self.accepted = {
            **{name: getattr(params, name) for name in INPUTS if name != "speed"},
            "speed": speed,
        }
        self.accepted_kind = self.kind.value
        self._syncing = True
        try:
            self._sync_sliders()
        finally:
            self._syncing = False
        self._write_url()
        self._schedule()

    def _sync_sliders(self):
        """Sliders to the accepted values; one already there (to rounding) is left alone, so
        a slider being dragged gets no echo of its own move."""
        for name, slider in self.sliders.items():
            value = min(max(self.accepted[name], slider.start), slider.end)
            if abs(slider.value - value) > 1e-9 * slider.step:
                slider.value = value

    def _refuse(self, error):
        """The one refusal line at the top of the main area (``error``: what and why)."""
        still = "nothing yet" if self.shown is None else _describe(*self.shown)
        self.message.object = (
            '<div id="message" style="color:#900;background:#fdd;padding:6px;'
            f'border:1px solid #c66">refused: {html.escape(str(error))}. Still shown: '
            f"{still}.</div>"
        )
        self.message.visible = True

    def _accept(self):
        self.message.visible = False

    def _schedule(self):
        self._generation += 1
        self.doc.add_timeout_callback(partial(self._solve_if_latest, self._generation), DEBOUNCE_MS)

    def _solve_if_latest(self, generation):
        if generation == self._generation:
            self.update()

    # ----- solving and drawing -----
    def update(self):
        """Solve the accepted inputs in a worker; the answer is drawn in the session's thread
        (a missing limit cycle shows its reason, a capped solve a refusal)."""
        if self._solving:
            return  # _solved starts the latest inputs when the one in work returns
        values, kind = dict(self.accepted), self.accepted_kind
        self._solving = True
        threading.Thread(target=self._solve, args=(values, kind), daemon=True).start()

    def _solve(self, values, kind):
        try:
            answer = lanes()["gait"].call(gait_view, values, kind, seconds=GAIT_WALL_S)
        except (ParameterError, WorkTimeout, WorkerLost) as error:
            answer = error
        except Exception as error:  # never a silent failure: the page says what it was
            answer = RuntimeError(f"{type(error).__name__}: {error}")
        self._next_tick(partial(self._solved, values, kind, answer))

    def _solved(self, values, kind, answer):
        self._solving = False
        if isinstance(answer, Exception):
            if isinstance(answer, WorkTimeout):
                answer = f"no answer for {_describe(values, kind)}: the solve {answer}"
            self._refuse(answer)
        else:
            self._show(values, kind, answer)
        if (values, kind) != (self.accepted, self.accepted_kind):
            self.update()

    def _show(self, values, kind, view):
        self.view = view
        self.shown = (values, kind)
        for renderer in self.human_renderers:
            renderer.visible = kind == "walk"
        if not view.converged:
            self.status.object = (
                f'<p id="status" style="color:#b00">No limit cycle: {view.reason}</p>'
            )
            self.numbers.object = ""
            self.verdict.object = ""
            for source in (self.stance_source, self.energy_source, self.multiplier_source):
                source.data = {key: [] for key in source.data}
            self.stride.clear()
        else:
            self._draw(view, kind)
        for button in self.download_buttons:
            button.disabled = not view.converged
        self.download_note.object = (
            ""
            if view.converged
            else '<span id="download_note">downloads need a limit cycle: none at these '
            "inputs</span>"
        )
        self.map.mark(values["stiffness"], values["angle"])
        self._request_map(values, kind, MAP_COST_PER_SOLVE * view.seconds)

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
        self.stride.show(view.frames)

    # ----- the (K, Theta) map -----
    def _request_map(self, values, kind, estimate):
        """Show the map of these inputs: cached, or computed unless ``estimate`` (s) is over
        the cap or one is in work (that one requests the latest when it ends)."""
        key = _map_key(values, kind)
        with _MAP_LOCK:
            cached = MAP_CACHE.get(key)
        if cached is not None:
            self._show_map(key, cached)
            return
        if self.atlas is not None:
            params, speed = check_inputs(values, kind)
            plane = self.atlas.stability_map_at(params, speed, kind)
            if plane is not None:
                self._show_map(key, plane, f" (from the atlas {self.atlas.path})")
                return
        if self._map_running is not None or key == self._map_failed:
            return
        if estimate > MAP_WALL_S:
            self.map_note.object = (
                f'<span id="map_note">no map at these inputs: it would take about '
                f"{estimate:.0f} s (one solve took {estimate / MAP_COST_PER_SOLVE:.2g} s), over "
                f"the {MAP_WALL_S:g} s cap</span>"
            )
            return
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
            result = lanes()["map"].call(
                stability_map, values, kind, seconds=MAP_WALL_S, progress=progress
            )
        except Exception as error:
            self._next_tick(partial(self._map_done, key, None, error))
            return
        with _MAP_LOCK:
            if len(MAP_CACHE) >= MAP_CACHE_SIZE:
                MAP_CACHE.pop(next(iter(MAP_CACHE)))
            MAP_CACHE[key] = result
        self._next_tick(partial(self._map_done, key, result, None))

    def _next_tick(self, callback):
        """Run ``callback`` in the session's thread; a closed session (browser gone) drops it."""
        if self._closed:
            return
        try:
            self.doc.add_next_tick_callback(callback)
        except Exception:
            pass

    def _map_done(self, key, result, error):
        self._map_running = None
        self.map_progress.visible = False
        if error is not None:
            self._map_failed = key
            self.map_note.object = f'<span id="map_note">no map at these inputs: {error}</span>'
        else:
            self._show_map(key, result)
        if self.shown is not None and _map_key(*self.shown) != key:
            self._request_map(*self.shown, MAP_COST_PER_SOLVE * self.view.seconds)

    def _show_map(self, key, result, source=""):
        if self._map_shown == key:
            return
        self._map_shown = key
        self.map.show(result)
        if self.shown is not None:
            self.map.mark(self.shown[0]["stiffness"], self.shown[0]["angle"])
        largest = result["largest"]
        self.map_note.object = (
            f'<span id="map_note">{np.isfinite(largest).sum()} limit cycles of '
            f"{largest.size} points{source}</span>"
        )

    def _on_map_tap(self, event):
        """A click picks the gait of the cell under it (its grid point, the map's value)."""
        if event.x is None or event.y is None:
            return
        cell = self.map.nearest(event.x, event.y)
        if cell is None:
            return
        self._syncing = True
        try:
            self.inputs["stiffness"].value = _text(cell[0])
        finally:
            self._syncing = False
        self.inputs["angle"].value = _text(cell[1])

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
        return io.StringIO(strict_json(self.view.result) + "\n")

    def _png(self):
        from ..report.plotting import gait_figure, plt

        figure_ = gait_figure(self._gait())
        buffer = io.BytesIO()
        figure_.savefig(buffer, format="png", dpi=120)
        plt.close(figure_)
        buffer.seek(0)
        return buffer


def build_page(human=None, atlas=None):
    """A new session's page (what the server calls per browser connection); ``atlas`` (an
    opened atlas, or None) gives the map of every plane it holds without computing it."""
    return Explorer(human, atlas).page()
