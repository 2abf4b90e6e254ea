"""The explorer's stride animation, played in the browser.

A gait's frames (:func:`.view.gait_view`'s ``frames``: the mass and each limb's roller centre,
m) go to the browser once, in one ColumnDataSource; a JavaScript timer (``setInterval``) copies
frame k into the one-row source the legs and roller feet are drawn from and emits its change
in the browser only (the column is replaced in place, not assigned, so nothing is sent back to
the server).  Play / pause is a Bokeh toggle the timer reads.
"""

from __future__ import annotations

import numpy as np
from bokeh.layouts import column
from bokeh.models import ColumnDataSource, CustomJS, Range1d, Toggle
from bokeh.plotting import figure

#: Time between frames (ms): 60 frames a stride, so a stride takes 3 s.
FRAME_MS = 50
#: The figure's width / height: its ranges keep this proportion (1 m across = 1 m up).
ASPECT = 3.0
#: The drawn columns: the mass (x, y), each limb's roller centre, the roller radius (m).
COLUMNS = ("x", "y", "limb1_x", "limb1_y", "limb2_x", "limb2_y", "r")
#: In the browser: frames.rollerwalk_player = {frame, timer}; one timer per page, started by
#: the first set of frames (or the page's load), reset to frame 0 by each new set.
PLAYER_JS = """
const player = frames.rollerwalk_player ??= {frame: 0, timer: null};
function draw() {
  const n = frames.get_length() ?? 0;
  for (const key of Object.keys(stick.data))
    stick.data[key] = n ? [frames.data[key][player.frame % n]] : [];
  stick.change.emit();  // redraws here; in place, so the server is not told
}
if (cb_obj === frames) player.frame = 0;
if (player.timer === null) {
  player.timer = setInterval(() => {
    const n = frames.get_length() ?? 0;
    if (play.active && n) {
      player.frame = (player.frame + 1) % n;
      draw();
    }
  }, period);
}
draw();
"""


class StrideFigure:
    """The stride's Bokeh layout (``layout``: a play / pause toggle above the figure);
    :meth:`show` sends a gait's frames, :meth:`clear` empties it."""

    def __init__(self):
        self.frames = ColumnDataSource({key: [] for key in COLUMNS}, name="stride_frames")
        self.stick = ColumnDataSource({key: [] for key in COLUMNS}, name="stride_stick")
        self.play = Toggle(label="play / pause", active=True, width=110, name="stride_play")
        # scales with the page's width, keeping its proportions (and the ranges' 1 m = 1 m)
        self.figure = figure(
            title="one stride",
            sizing_mode="scale_width",
            aspect_ratio=ASPECT,
            x_range=Range1d(-1.0, 1.0),
            y_range=Range1d(-0.1, 1.3),
            css_classes=["stick-figure"],
        )
        self.figure.line([-5, 10], [0, 0], color="black")
        for limb, colour in (("limb1", "royalblue"), ("limb2", "darkorange")):
            self.figure.segment(
                f"{limb}_x", f"{limb}_y", "x", "y", source=self.stick, color=colour, line_width=3
            )
            self.figure.circle(
                f"{limb}_x",
                f"{limb}_y",
                radius="r",
                source=self.stick,
                fill_alpha=0.2,
                color=colour,
            )
        self.figure.scatter("x", "y", source=self.stick, size=16, color="black")
        player = CustomJS(
            args=dict(frames=self.frames, stick=self.stick, play=self.play, period=FRAME_MS),
            code=PLAYER_JS,
        )
        self.frames.js_on_change("data", player)
        self.play.js_on_change("active", player)  # (and so the page holds the frames)
        self.player = player
        self.layout = column(self.play, self.figure, sizing_mode="stretch_width")

    def start_on_load(self, doc):
        """Start the browser's timer when ``doc`` (the session's document) is loaded."""
        doc.js_on_event("document_ready", self.player)

    def show(self, frames: dict):
        """Send one gait's frames (:func:`.view.gait_view`'s) and fit the ranges around them."""
        n = len(frames["x"])
        self.frames.data = {
            **{key: np.asarray(frames[key], float) for key in COLUMNS if key != "r"},
            "r": np.full(n, float(frames["radius"])),
        }
        top = float(np.max(frames["y"])) + 0.25
        self.figure.y_range.start, self.figure.y_range.end = -0.1, top
        span = (top + 0.1) * ASPECT
        centre = 0.5 * (float(np.min(frames["limb1_x"])) + float(np.max(frames["limb2_x"])))
        self.figure.x_range.start = centre - span / 2
        self.figure.x_range.end = centre + span / 2

    def clear(self):
        self.frames.data = {key: [] for key in COLUMNS}
