"""The explorer's (K, Theta) map as a Bokeh figure: one cell per grid point coloured by its
largest non-trivial Floquet multiplier modulus |lambda| on a diverging palette split at
|lambda| = 1 (blue below: stable, red above: unstable; a log scale, so 1/2 and 2 are equally
far from the split), grey where no limit cycle was found, a colour bar, and a black outline on
the picked cell (the others keep their colour).
"""

from __future__ import annotations

import numpy as np
from bokeh.models import ColorBar, ColumnDataSource, FixedTicker, LogColorMapper
from bokeh.palettes import RdBu10
from bokeh.plotting import figure

#: Blue (|lambda| < 1, stable) to red (> 1, unstable): ColorBrewer's RdBu without its two
#: palest colours, so a cell just either side of 1 is plainly blue or red (and none is near
#: the grey of no limit cycle); an even count, so 1 is a colour edge.
PALETTE = RdBu10[:4] + RdBu10[6:]
#: The colour bar's ends (|lambda|): symmetric about 1 on the log scale; beyond, the end colour.
LAMBDA_RANGE = (0.25, 4.0)
#: Cells with no limit cycle.
NO_CYCLE = "#8c8c8c"


def colour_mapper() -> LogColorMapper:
    low, high = LAMBDA_RANGE
    return LogColorMapper(
        palette=list(PALETTE),
        low=low,
        high=high,
        low_color=PALETTE[0],
        high_color=PALETTE[-1],
        nan_color=NO_CYCLE,
    )


class MapFigure:
    """The figure and its sources: ``show(result)`` draws a stability_map result,
    ``mark(K, angle)`` puts the star on the page's gait and outlines its cell."""

    def __init__(self):
        self.cells = ColumnDataSource(dict(K=[], angle=[], largest=[], width=[], height=[]))
        self.pick = ColumnDataSource(dict(K=[], angle=[], width=[], height=[]))
        self.point = ColumnDataSource(dict(K=[], angle=[]))
        self.grid = None  # (K axis, Theta axis) of the map shown
        mapper = colour_mapper()
        fig = figure(
            title="(K, Theta) map: largest non-trivial |multiplier| (click a cell to pick it)",
            height=340,
            sizing_mode="stretch_width",
            tools="tap",
            css_classes=["map-figure"],
            name="map",
        )
        cells = fig.rect(
            "K",
            "angle",
            "width",
            "height",
            source=self.cells,
            fill_color={"field": "largest", "transform": mapper},
            line_color=None,
            name="map_cells",
        )
        # a tap selects a cell; no other cell fades (the outline below shows the pick)
        cells.selection_glyph = cells.glyph.clone()
        cells.nonselection_glyph = cells.glyph.clone()
        fig.rect(
            "K",
            "angle",
            "width",
            "height",
            source=self.pick,
            fill_color=None,
            line_color="black",
            line_width=3,
        )
        fig.scatter("K", "angle", source=self.point, size=14, marker="star", color="black")
        # the grey swatch of the legend: a glyph at no place (a legend swatch needs a row)
        fig.rect(
            [np.nan],
            [np.nan],
            1,
            1,
            fill_color=NO_CYCLE,
            line_color=None,
            legend_label="no limit cycle",
            name="no_cycle",
        )
        fig.legend.location = "top_left"
        fig.legend.background_fill_alpha = 0.8
        low, high = LAMBDA_RANGE
        fig.add_layout(
            ColorBar(
                color_mapper=mapper,
                ticker=FixedTicker(ticks=[low, 0.5, 1.0, 2.0, high]),
                title="|lambda|: blue < 1 stable, red > 1 unstable",
                name="map_colour_bar",
                width=14,
            ),
            "right",
        )
        fig.xaxis.axis_label = "K (N/m)"
        fig.yaxis.axis_label = "Theta (deg)"
        self.figure = fig

    def show(self, result: dict):
        K, angle = np.meshgrid(result["stiffness"], result["angle"])
        self.grid = (result["stiffness"], result["angle"])
        self.cells.data = dict(
            K=K.ravel(),
            angle=angle.ravel(),
            largest=result["largest"].ravel(),
            width=np.full(K.size, np.diff(result["stiffness"])[0]),
            height=np.full(K.size, np.diff(result["angle"])[0]),
        )
        self.cells.selected.indices = []

    def nearest(self, K: float, angle: float):
        """The grid point (K, Theta) of the cell holding (K, angle), None outside the map."""
        if self.grid is None:
            return None
        point = []
        for axis, value in zip(self.grid, (K, angle)):
            half = 0.5 * (axis[1] - axis[0])
            if not axis[0] - half <= value <= axis[-1] + half:
                return None
            point.append(float(axis[np.argmin(np.abs(axis - value))]))
        return tuple(point)

    def mark(self, K: float, angle: float):
        self.point.data = dict(K=[K], angle=[angle])
        cell = self.nearest(K, angle)
        if cell is None:
            self.pick.data = dict(K=[], angle=[], width=[], height=[])
            return
        width, height = (float(axis[1] - axis[0]) for axis in self.grid)
        self.pick.data = dict(K=[cell[0]], angle=[cell[1]], width=[width], height=[height])
