"""Sliders that work live in Jupyter and in the static HTML book, from one code path.

Static HTML runs no Python, so a slider whose callback redraws a figure would do nothing in the
rendered book. Instead a chapter declares what it sweeps; :func:`slider` draws every frame once,
as a PNG, into an ``ipywidgets.Stack`` of ``Image`` widgets, and links the slider's index to the
stack's ``selected_index`` in the browser (``jslink``). The same widget works in a live kernel and in
the saved page, where the widget manager restores the state and the link runs client-side.

Page weight: each frame costs about 1.33 times its PNG size (base64) plus about 2 KB of widget state,
so keep frames few and small (``dpi``).
"""
from __future__ import annotations

import io
from collections.abc import Callable, Sequence

import ipywidgets as widgets
import matplotlib.pyplot as plt

__all__ = ["slider", "png"]


def png(fig, dpi: int = 80) -> bytes:
    """The PNG bytes of ``fig``; the figure is closed so that it is not displayed as well."""
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": None})
    plt.close(fig)
    return buf.getvalue()


def slider(draw: Callable, values: Sequence, *, description: str, fmt: str = "{:g}",
           value=None, dpi: int = 80) -> widgets.VBox:
    """A slider over ``values`` that switches between precomputed figures ``draw(v)``.

    Parameters
    ----------
    draw : callable
        ``draw(v)`` returns a matplotlib Figure for the parameter value ``v``.
    values : sequence
        The parameter values to precompute (a few to a few dozen).
    description : str
        The slider's label, with units (e.g. ``"H1/3 (m)"``).
    fmt : str
        Format of a value in the slider's readout.
    value : optional
        The initial value (default: the first).
    dpi : int
        Resolution of the frames.
    """
    values = list(values)
    if not values:
        raise ValueError("slider needs at least one value to draw")
    start = values.index(value) if value is not None else 0
    frames = [widgets.Image(value=png(draw(v), dpi), format="png") for v in values]
    stack = widgets.Stack(frames, selected_index=start)
    control = widgets.SelectionSlider(options=[(fmt.format(v), i) for i, v in enumerate(values)], index=start,
                                      description=description, continuous_update=True,
                                      style={"description_width": "initial"},
                                      layout=widgets.Layout(width="60%"))
    widgets.jslink((control, "index"), (stack, "selected_index"))
    return widgets.VBox([control, stack])
