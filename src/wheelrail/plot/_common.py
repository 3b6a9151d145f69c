"""What every plot module shares: a new pyplot-free figure, and the atomic PNG writer."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from matplotlib.axes import Axes


def new_axes(ax: Axes | None, figsize: tuple[float, float] = (7.0, 4.2)) -> Axes:
    """``ax``, or the axes of a new figure (no pyplot: any backend, no global state)."""
    if ax is not None:
        return ax
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained").add_subplot()


def save_figure(ax: Any, path: str | Path, dpi: int = 130) -> Path:
    """Save the figure holding ``ax`` (Axes or Figure) as PNG at ``path``, atomically.

    Closes it if pyplot made it (pyplot keeps its figures alive); returns the path.
    """
    from matplotlib.figure import Figure

    from wheelrail.io import atomic_path

    fig = ax if isinstance(ax, Figure) else ax.get_figure(root=True)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format="png")
    if "matplotlib.pyplot" in sys.modules:
        import matplotlib.pyplot as plt

        plt.close(fig)
    return Path(path)
