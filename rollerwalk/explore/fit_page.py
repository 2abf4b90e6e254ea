"""The explorer's "your trial" section: upload a file, fit it as ``rollerwalk fit`` does, see
the fit beside the data and download its JSON.

The sidebar holds the upload and its inputs (:data:`.upload.FIELDS`), the fit and cancel
buttons, the progress bar and the JSON download; the main area the fitted forces over the data's
mean +- SD, the parameters with their 95 % intervals and rms errors, the flags and the notes.
A fit runs in the server's fit worker (:mod:`.work`) under FIT_WALL_S; the page's refusal line
(``refuse``) says why a file or an input cannot be used, or why there is no fit.
"""

from __future__ import annotations

import html
import io
import shlex
import threading
import time
from functools import partial

import panel as pn
from bokeh.models import ColumnDataSource
from bokeh.plotting import figure

from ..model.declarations import PARAMETERS as DECLARED
from ..model.parameters import ParameterError
from .upload import (
    ACCEPT,
    FIELDS,
    fit_arguments,
    fit_upload,
    page_words,
    private_copy,
    upload_name,
)
from .work import WorkCancelled, WorkerLost, WorkTimeout

#: Wall-time cap of one fit (s): the default options on one core took 38 s of CPU (4.4 min
#: of wall time on a machine loaded 13-fold) for the 5-stance C3D in data/ with its bootstrap,
#: seconds for averaged curves.
FIT_WALL_S = 600.0
#: The fitted parameters shown: result key -> (label, unit), as declared.
PARAMETERS = {
    name: (DECLARED[name].title, DECLARED[name].unit)
    for name in ("radius", "stiffness", "angle", "retraction")
}
PLOT = dict(height=260, sizing_mode="stretch_width", toolbar_location="above")


def _number(value) -> str:
    return "-" if value is None else f"{value:.6g}"


class FitSection:
    """One session's upload and fit.  ``lane``: the worker lane fits run in; ``refuse(text)``
    shows the page's one-line refusal, ``accept()`` hides it; ``next_tick(callback)`` runs a
    callback in the session's thread."""

    def __init__(self, lane, refuse, accept, next_tick):
        self._lane, self._refuse, self._accept, self._next_tick = lane, refuse, accept, next_tick
        self._cancel = None  # the running fit's cancel event
        self._started = 0.0
        self.view = None  # the last FitView shown
        self.file = pn.widgets.FileInput(accept=ACCEPT, css_classes=["upload-file"])
        self.fields = {
            key: pn.widgets.TextInput(
                label=f"{label} ({unit})",
                value=default,
                placeholder="from the file" if not default else "",
                width=105,
                css_classes=[f"upload-{key}"],
            )
            for key, (label, unit, default) in FIELDS.items()
        }
        self.fit_button = pn.widgets.Button(
            label="fit this trial", color="primary", css_classes=["fit-button"]
        )
        self.cancel_button = pn.widgets.Button(
            label="cancel", disabled=True, css_classes=["cancel-button"]
        )
        self.progress = pn.indicators.Progress(value=0, max=100, visible=False, width=300)
        self.status = pn.pane.HTML("", sizing_mode="stretch_width")
        self.loader_notes = pn.pane.HTML("", sizing_mode="stretch_width")
        self.download = pn.widgets.FileDownload(
            callback=self._json, filename="fit.json", label="fit JSON", disabled=True
        )
        self.table = pn.pane.HTML("", sizing_mode="stretch_width")
        self.notes = pn.pane.HTML("", sizing_mode="stretch_width")
        columns = ("percent",) + tuple(
            f"{comp}{end}" for comp in ("fx", "fy") for end in ("", "_lo", "_hi", "_model")
        )
        self.source = ColumnDataSource({key: [] for key in columns})
        self.figures = {}
        for comp, title in (("fy", "vertical"), ("fx", "fore-aft")):
            fig = figure(title=f"your trial: {title} ground reaction", **PLOT)
            fig.varea(
                "percent",
                f"{comp}_lo",
                f"{comp}_hi",
                source=self.source,
                color="grey",
                alpha=0.25,
                legend_label="data mean +- SD",
            )
            fig.line("percent", comp, source=self.source, color="dimgrey", legend_label="data")
            fig.line(
                "percent",
                f"{comp}_model",
                source=self.source,
                color="firebrick",
                line_width=2,
                legend_label="fitted model",
            )
            fig.xaxis.axis_label = "% stance"
            fig.yaxis.axis_label = f"{comp.capitalize()} (BW)"
            fig.legend.location = "bottom_center" if comp == "fy" else "top_left"
            fig.legend.label_text_font_size = "9pt"
            self.figures[comp] = fig
        self.results = pn.Column(
            "### Your trial's fit",
            self.table,
            pn.GridBox(
                pn.pane.Bokeh(self.figures["fy"]),
                pn.pane.Bokeh(self.figures["fx"]),
                ncols=2,
                sizing_mode="stretch_width",
            ),
            self.notes,
            visible=False,
            sizing_mode="stretch_width",
            css_classes=["fit-results"],
        )
        self.file.param.watch(self._on_file, "value")
        self.fit_button.on_click(self._on_fit)
        self.cancel_button.on_click(self.cancel)

    def controls(self):
        """The sidebar's part: the upload, its inputs, the buttons, progress and download."""
        return pn.Column(
            "### Your trial",
            pn.pane.HTML(
                "<small>C3D with force plates, OpenSim .mot/.sto, a force table or a rollerwalk "
                "averaged CSV; fitted as <code>rollerwalk fit FILE</code> does.</small>"
            ),
            self.file,
            pn.Row(*self.fields.values()),
            pn.Row(self.fit_button, self.cancel_button),
            self.progress,
            self.status,
            self.loader_notes,
            self.download,
            sizing_mode="stretch_width",
        )

    # ----- running a fit -----
    def _on_file(self, _event):
        if self._cancel is None and self.file.value:
            self._say(
                f"ready: {self.file.filename} ({len(self.file.value) / 1e3:.0f} kB); give what "
                "the file lacks and fit it"
            )

    def _on_fit(self, _event=None):
        if self._cancel is not None:
            return  # one fit at a time: the running one has its cancel button
        try:
            if not self.file.value:
                raise ParameterError("choose a trial's file to upload first")
            name = upload_name(self.file.filename)
            argv = fit_arguments(name, {k: w.value for k, w in self.fields.items()})
        except ParameterError as error:
            self._refuse(error)
            return
        self._accept()
        self._cancel = threading.Event()
        self._started = time.monotonic()
        self.fit_button.disabled, self.cancel_button.disabled = True, False
        self.progress.value, self.progress.visible = 0, True
        self.loader_notes.object = ""
        self._say(f"fitting {name}: reading the file...")
        content = bytes(self.file.value)
        threading.Thread(
            target=self._run, args=(name, content, argv, self._cancel), daemon=True
        ).start()

    def cancel(self, _event=None):
        """Stop the fit in work (its worker is killed and replaced), if any."""
        if self._cancel is not None:
            self._cancel.set()
            self._say("cancelling...")

    def _run(self, name, content, argv, cancel):
        try:
            with private_copy(name, content) as path:
                answer = self._lane.call(
                    fit_upload,
                    path,
                    argv,
                    seconds=FIT_WALL_S,
                    progress=lambda *values: self._next_tick(partial(self._progress, *values)),
                    cancel=cancel,
                )
        except Exception as error:  # the page says what it was (a refusal line)
            answer = error
        self._next_tick(partial(self._done, name, argv, answer))

    def _progress(self, kind, *values):
        if kind == "notes":
            self.loader_notes.object = "".join(
                f'<p class="loader-note"><small>loader: {html.escape(page_words(n))}</small></p>'
                for n in values[0]
            )
            self._say("fitting: the file is read, solving the grid...")
        elif kind == "stage":
            desc, percent = values
            self.progress.value = percent
            self._say(f"fitting: {desc} {percent} %")

    def _done(self, name, argv, answer):
        self._cancel = None
        self.fit_button.disabled, self.cancel_button.disabled = False, True
        self.progress.visible = False
        if isinstance(answer, WorkCancelled):
            self._say(f"the fit of {name} was cancelled")
        elif isinstance(answer, Exception):
            self._say("")
            self._refuse(_why(name, answer))
        else:
            self._show(answer, argv)

    def _say(self, text):
        if text and self._cancel is not None:
            text += f" ({time.monotonic() - self._started:.0f} s of at most {FIT_WALL_S:.0f})"
        self.status.object = f'<p id="fit_status">{html.escape(text)}</p>' if text else ""

    # ----- the fit on the page -----
    def _show(self, view, argv):
        self.view = view
        result, curves = view.result, view.curves
        self._say(
            f"fitted {result['source']} in {time.monotonic() - self._started:.0f} s; the same "
            f"as: rollerwalk fit {shlex.join(argv)}"
        )
        self.download.disabled = False
        self.download.filename = f"{result['source'].rsplit('.', 1)[0]}_fit.json"
        data = {"percent": curves["percent"]}
        for comp in ("fx", "fy"):
            mean, sd = curves[f"{comp}_mean"], curves[f"{comp}_sd"]
            data |= {
                comp: mean,
                f"{comp}_lo": mean - sd,
                f"{comp}_hi": mean + sd,
                f"{comp}_model": curves[f"{comp}_model"],
            }
            rms = result[f"rms_{comp}_percent_bw"]
            self.figures[comp].title.text = (
                f"your trial: {comp.capitalize()} (BW), rms error {rms:.2f} % BW, "
                f"{result['n_stances']} stances"
            )
        self.source.data = data
        self.table.object = _table(result)
        self._show_notes(result)
        self.results.visible = True

    def _show_notes(self, result):
        """The fit's flags (on the box's or a constraint's edge), its notes and the loader's."""
        flags = []
        if result["on_box_edge"]:
            flags.append(f"on the search box's edge in {', '.join(result['on_box_edge'])}")
        if result["on_constraint_edge"]:
            flags.append(
                f"on the 1-SD edge of the {' and '.join(result['on_constraint_edge'])} constraint"
            )
        items = [f'<li class="fit-flag"><b>flag:</b> {html.escape(f)}</li>' for f in flags]
        items += [f"<li><b>fit:</b> {html.escape(n)}</li>" for n in result["notes"]]
        items += [
            f"<li><b>loader:</b> {html.escape(page_words(n))}</li>" for n in result["input_notes"]
        ]
        self.notes.object = f'<ul id="fit_notes">{"".join(items)}</ul>'

    def _json(self):
        if self.view is None:
            raise ValueError("no fit to download")
        return io.StringIO(self.view.json)


def _why(name: str, error: Exception) -> str:
    """The refusal line of a failed fit."""
    from ..data.fit import FitError

    if isinstance(error, FitError):
        return f"no fit of {name}: {error}"
    if isinstance(error, WorkTimeout):
        return f"no fit of {name}: the fit {error}"
    if isinstance(error, WorkerLost):
        return f"no fit of {name}: {error}"
    return str(error) if isinstance(error, ValueError) else f"{type(error).__name__}: {error}"


def _table(result: dict) -> str:
    """The fitted parameters with their 95 % intervals, the rms errors and the gait's measures
    against the data's (ids fit_<name>, fit_<name>_interval, fit_rms_fx, ...)."""
    intervals = result["intervals"]
    rows = []
    for key, (label, unit) in PARAMETERS.items():
        if key == "retraction" and key not in intervals and not result[key]:
            continue
        low, high = intervals.get(key, (None, None))
        shown = "fixed" if key not in intervals else f"{_number(low)} - {_number(high)}"
        rows.append(
            f'<tr><td>{label}</td><td id="fit_{key}" style="text-align:right">'
            f'{_number(result[key])}</td><td>{unit}</td><td id="fit_{key}_interval">{shown}'
            "</td></tr>"
        )
    for comp in ("fx", "fy"):
        rows.append(
            f"<tr><td>rms error {comp.capitalize()}</td>"
            f'<td id="fit_rms_{comp}" style="text-align:right">'
            f"{_number(result[f'rms_{comp}_percent_bw'])}</td><td>% BW</td><td></td></tr>"
        )
    for key, label, unit in (("cadence", "cadence", "steps/s"), ("step_length", "step", "m")):
        rows.append(
            f"<tr><td>{label}: model</td><td style='text-align:right'>"
            f"{_number(result[f'{key}_model'])}</td><td>{unit}</td><td>data "
            f"{_number(result[f'{key}_data'])} +- {_number(result[f'{key}_sd'])}</td></tr>"
        )
    method = html.escape(result["interval_method"] or "none")
    verdict = "stable" if result["stable"] else "unstable"
    return (
        f'<table id="fit_table"><tr><th></th><th>fitted</th><th></th><th>95 % interval '
        f"({method})</th></tr>{''.join(rows)}</table>"
        f'<p id="fit_verdict">fitted gait: {verdict} (Floquet); {result["region_points"]} of '
        f"{result['grid_points']} grid gaits within 1 SD of cadence and step length</p>"
    )
