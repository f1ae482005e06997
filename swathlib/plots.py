"""Figures: one function per figure of the report (Figs 1-14) and of the book.

Every function takes data (or computes it from swathlib) and returns a matplotlib Figure; none
writes files. Units on the axes are those a seakeeping engineer reads (m, deg, rad/s).
"""
from __future__ import annotations

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

from . import report, seaway

__all__ = ["fig14_spectra"]


def fig14_spectra(h13: float = report.H13_SEA_STATE_6, ax=None):
    """Figure 14: the Pierson-Moskowitz spectra at 0 and 10 kn (head seas) with the sine-wave approximation.

    The spectrum is drawn in encounter frequency (energy is conserved by the map); the bars are the
    sine waves of Appendix A as printed, drawn as the density ``a_i^2 / (4 d_omega)`` that the report's
    convention ``a_i = 2 sqrt(m0_i)`` implies (:func:`swathlib.seaway.sine_wave_amplitudes`), so that a
    bar stands at the band's mean spectral density. The textbook density ``a_i^2 / (2 d_omega)`` would
    stand twice as high.
    """
    if ax is None:
        fig, ax = plt.subplots(figsize=(7, 4), layout="constrained")
    else:
        fig = ax.figure
    we = np.linspace(0.2, 2.2, 400)
    for speed, color in ((0.0, "C0"), (10.0, "C1")):
        table = report.appendix_a(speed)
        ax.plot(we, seaway.encounter_spectrum(we, h13, speed), color=color, label=f"P-M spectrum, {speed:g} kn")
        d = float(np.diff(table.omega_e.values).mean())
        dens = table.amplitude.values**2 / (4 * d)
        ax.bar(table.omega_e.values, dens, width=d * 0.8, alpha=0.35, color=color,
               label=f"{table.sizes['omega_e']} sine waves, {speed:g} kn (a²/4Δω)")
    ax.set_xlabel("encounter frequency ω (rad/s)")
    ax.set_ylabel("spectral density (m² s)")
    ax.set_title(f"Figure 14: Pierson-Moskowitz spectra, sea state 6 (H1/3 = {h13:g} m), head seas")
    ax.legend(fontsize=8)
    return fig


def save_figure(fig, path, dpi: int = 110):
    """Save ``fig`` as PNG at ``path`` atomically and close it; return the PNG bytes."""
    import io as _io
    import os
    import tempfile
    from pathlib import Path

    buf = _io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi, metadata={"Software": None})
    plt.close(fig)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    with os.fdopen(fd, "wb") as fh:
        fh.write(buf.getvalue())
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)
    return buf.getvalue()


def readme_figure(path):
    """Figure 14, written to ``path`` (the README's picture) and returned for display.

    The introduction chapter calls this, so the README shows exactly a figure that the book's build
    produced (the test suite compares the bytes).
    """
    from IPython.display import Image

    return Image(data=save_figure(fig14_spectra(), path), format="png")
