"""Figures: one function per figure of the report (Figs 1-14) and of the book.

Every function takes data (or computes it from swathlib) and returns a matplotlib Figure; none
writes files. Units on the axes are those a seakeeping engineer reads (m, deg, rad/s).
"""
from __future__ import annotations

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

from . import report, seaway, timedomain

__all__ = ["fig14_spectra", "sine_wave_approximation", "encounter_mapping", "save_figure", "readme_figure",
           "plot_radiation_fit", "plot_radiation_kernel"]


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


def sine_wave_approximation(h13: float = report.H13_SEA_STATE_6, n_waves: int = 12, speed_knots: float = 0.0,
                            band=(0.34, 1.36), seed: int = 1, duration: float = 300.0):
    """The spectrum split into ``n_waves`` equal bands, the report's amplitudes, and one realisation.

    Left: the spectrum and the density ``a_i^2 / (4 d_omega)`` of each sine wave (report's convention).
    Right: the elevation at the origin over ``duration`` seconds for seeded random phases; its
    significant height ``4 std`` is close to ``sqrt(2) H1/3`` under the report's convention.
    """
    lo, hi = band
    d = (hi - lo) / n_waves
    we = lo + d * (np.arange(n_waves) + 0.5)
    a = seaway.sine_wave_amplitudes(h13, we, speed_knots)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.6), layout="constrained", width_ratios=(1, 1.4))
    w = np.linspace(0.25, 2.0, 400)
    ax1.plot(w, seaway.encounter_spectrum(w, h13, speed_knots), "k", label="Pierson-Moskowitz")
    ax1.bar(we, a**2 / (4 * d), width=0.85 * d, alpha=0.4, label=f"{n_waves} sine waves")
    ax1.set(xlabel="encounter frequency ω (rad/s)", ylabel="spectral density (m² s)", ylim=(0, None),
            title=f"H1/3 = {h13:g} m, {speed_knots:g} kn")
    ax1.legend(fontsize=8)
    t = np.linspace(0, duration, 3000)
    eta = seaway.elevation(t, a, we, seaway.random_phases(n_waves, seed), speed_knots=speed_knots)
    ax2.plot(t, eta, lw=0.8)
    ax2.set(xlabel="time (s)", ylabel="elevation ζ (m)",
            title=f"one realisation: 4σ = {4 * eta.std():.2f} m (√2 H1/3 = {np.sqrt(2) * h13:.2f} m)")
    ax2.set_ylim(-1.6 * h13, 1.6 * h13)
    return fig


def encounter_mapping(speeds=(0.0, 5.0, 10.0, 20.0), ax=None):
    """Encounter frequency against wave frequency in head seas, ``omega_e = omega + omega^2 U0 / g``."""
    if ax is None:
        fig, ax = plt.subplots(figsize=(5, 4), layout="constrained")
    else:
        fig = ax.figure
    w = np.linspace(0, 1.6, 200)
    for s in speeds:
        ax.plot(w, seaway.encounter_frequency(w, s), label=f"{s:g} kn")
    table = report.appendix_a(10)
    ax.plot(seaway.wave_frequency(table.omega_e.values, 10), table.omega_e.values, "o", ms=4, color="C2",
            label="Appendix A, 10 kn")
    ax.set(xlabel="wave frequency ω (rad/s)", ylabel="encounter frequency ω_e (rad/s)",
           title="Head seas: encounter frequency")
    ax.legend(fontsize=8)
    return fig


def _box(ax, xy, text, w=1.6, h=0.7, color="#dbe9f6"):
    from matplotlib.patches import FancyBboxPatch

    x, y = xy
    ax.add_patch(FancyBboxPatch((x - w / 2, y - h / 2), w, h, boxstyle="round,pad=0.04", fc=color, ec="0.3"))
    ax.text(x, y, text, ha="center", va="center", fontsize=8.5, wrap=True)


def _arrow(ax, start, end, text=None, **kw):
    ax.annotate("", xy=end, xytext=start, arrowprops=dict(arrowstyle="-|>", color="0.25", lw=1.1, **kw))
    if text:
        ax.text((start[0] + end[0]) / 2, (start[1] + end[1]) / 2 + 0.12, text, ha="center", va="bottom", fontsize=8)


def fig2_controller_flowchart(controller=None):
    """Figure 2 (lost in the OCR), redrawn: the fin-angle controller as a chain of blocks.

    The blocks follow the report's text: the order is proportional to heave velocity, clipped,
    passed through a first-order lag implemented by Tustin's method (block 4), and rate limited.
    """
    from .controller import FinController
    from .constants import DEG

    c = controller or FinController()
    fig, ax = plt.subplots(figsize=(10, 2.2), layout="constrained")
    a, b = c.tustin_coefficients()
    blocks = [
        ("1. fin order\n" + rf"$\delta_{{ORD}} = \gamma \dot Z_0$" + f"\nγ = {c.gain / DEG:.3f}°/(m/s)", "#fde9d9"),
        ("2. clip\n" + rf"$|\delta| \leq \delta_{{MAX}}$" + f"\n= {c.delta_max / DEG:g}°", "#dbe9f6"),
        ("3. first-order lag\n" + r"$1/(\tau s + 1)$" + f"\nτ = {c.tau:g} s", "#dbe9f6"),
        ("4. Tustin\n" + r"$y_k = a y_{k-1} + b(c_k + c_{k-1})$" + f"\na = {a:.3f}, b = {b:.3f}", "#e2efda"),
        ("5. rate limit\n" + rf"$|\dot\delta| \leq \dot\delta_{{MAX}}$" + f"\n= {c.rate_max / DEG:g}°/s", "#dbe9f6"),
    ]
    xs = np.arange(len(blocks)) * 2.0 + 1.2
    for x, (text, color) in zip(xs, blocks):
        _box(ax, (x, 0.5), text, w=1.75, h=0.95, color=color)
    _arrow(ax, (-0.5, 0.5), (xs[0] - 0.9, 0.5), r"$\dot Z_0(t)$")
    for x0, x1 in zip(xs[:-1], xs[1:]):
        _arrow(ax, (x0 + 0.88, 0.5), (x1 - 0.88, 0.5))
    _arrow(ax, (xs[-1] + 0.88, 0.5), (xs[-1] + 1.8, 0.5), r"$\delta(kT)$")
    ax.text(xs[2] + 1.0, -0.15, f"sampled every T = {c.sample_time:g} s (blocks 3-4 are one Tustin filter)",
            ha="center", fontsize=8, color="0.3")
    ax.set(xlim=(-0.6, xs[-1] + 1.9), ylim=(-0.3, 1.1))
    ax.axis("off")
    ax.set_title("Figure 2: flowchart for the fin angle controller (redrawn from the text)", fontsize=10)
    return fig


def controller_response(controller=None, amplitude: float = 2.0, omega: float = 0.9, duration: float = 30.0):
    """The controller's chain on a test signal: a heave velocity ``amplitude sin(omega t)`` from rest.

    Shows the fin order, the clipped order, the lagged order and the fin angle, so that the effect of
    each block (and of the gain and tau) is visible.
    """
    from .controller import FinController
    from .constants import DEG

    c = controller or FinController()
    t = np.arange(0.0, duration, c.sample_time)
    u = amplitude * np.sin(omega * t)
    run = c.run(u)
    clipped = np.clip(run.order, -c.delta_max, c.delta_max)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 5), sharex=True, layout="constrained", height_ratios=(1, 2))
    ax1.plot(t, u, "k", lw=1)
    ax1.set(ylabel="Ż0 (m/s)", title=f"test input: {amplitude:g} sin({omega:g} t) m/s; γ = {c.gain / DEG:.3g}°/(m/s), τ = {c.tau:g} s")
    ax2.plot(t, run.order / DEG, color="0.6", lw=1, label="fin order γŻ0")
    ax2.plot(t, clipped / DEG, "C1--", lw=1, label="clipped order")
    ax2.plot(t, run.angle / DEG, "C0", lw=1.6, label="fin angle δ (lag + rate limit)")
    for s in (-1, 1):
        ax2.axhline(s * c.delta_max / DEG, color="C3", lw=0.6, ls=":")
    ax2.set(xlabel="time (s)", ylabel="angle (deg)", ylim=(-1.6 * c.delta_max / DEG, 1.6 * c.delta_max / DEG))
    ax2.legend(fontsize=8, loc="upper right")
    return fig


def tustin_step_response(taus=(0.3, 1.0), sample_time: float = 0.1, duration: float = 3.0):
    """Step response of the Tustin lag against the continuous ``1 - exp(-t / tau)``, and the error."""
    from .controller import FinController

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.2), layout="constrained")
    for i, tau in enumerate(taus):
        c = FinController(tau=tau, sample_time=sample_time, delta_max=1e3, rate_max=1e6, gain=1.0)
        t = np.arange(0.0, duration, sample_time)
        y = c.run(np.ones_like(t)).angle
        exact = 1 - np.exp(-t / tau)
        ax1.plot(t, exact, color=f"C{i}", lw=1, label=f"1 − exp(−t/τ), τ = {tau:g} s")
        ax1.plot(t, y, "o", color=f"C{i}", ms=3, label=f"Tustin, T = {sample_time:g} s")
        ax2.plot(t, y - exact, "o-", color=f"C{i}", ms=3, lw=0.8, label=f"τ = {tau:g} s")
    ax1.set(xlabel="time (s)", ylabel="response to a unit step", title="Tustin lag: step response")
    ax2.set(xlabel="time (s)", ylabel="Tustin − exact", title="discretisation error")
    ax1.legend(fontsize=7)
    ax2.legend(fontsize=7)
    return fig


def fig1_velocity_vectors():
    """Figure 1 (lost in the OCR), redrawn: the velocities that set the viscous lift and drag.

    Left, a hull section M seen from the side: the water's velocity relative to the section has an
    axial part V1 (about -U0: the water streams aft) and a normal part V2 (up positive: water moving up
    past the hull, from heave, pitch rate and the waves' orbital velocity); the angle of attack is
    alpha = atan2(V2, -V1) and lift and drag act along the normal. Right, a fin R with its deflection
    delta (trailing edge up positive), which reduces the fin's angle of attack to alpha - delta.
    """
    from matplotlib.patches import Ellipse, Polygon

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 3.8), layout="constrained")
    arrow = dict(arrowstyle="-|>", lw=1.6)
    # hull section
    ax1.add_patch(Ellipse((0, 0), 3.2, 0.9, fc="#cfd8e3", ec="0.3"))
    ax1.axhline(0, color="0.6", lw=0.6, ls="--")
    ax1.annotate("", xy=(-1.9, 0.0), xytext=(0.1, 0.0), arrowprops=dict(color="C0", **arrow))
    ax1.text(-1.0, -0.25, r"$V_1 \approx -U_0$", color="C0", ha="center", va="top")
    ax1.annotate("", xy=(0.1, 0.9), xytext=(0.1, 0.0), arrowprops=dict(color="C1", **arrow))
    ax1.text(0.2, 0.45, r"$V_2$", color="C1")
    ax1.annotate("", xy=(-1.9, 0.9), xytext=(0.1, 0.0), arrowprops=dict(color="C3", **arrow))
    ax1.text(-1.4, 0.75, r"$V_{BM}$", color="C3")
    ax1.text(-0.5, 0.12, r"$\alpha_{BM}$", fontsize=11)
    ax1.annotate("", xy=(1.3, 1.3), xytext=(1.3, 0.3), arrowprops=dict(color="k", **arrow))
    ax1.text(1.4, 0.8, r"$L_{BM} + D_{BM}$" + "\n(along the normal)", fontsize=9, va="center")
    ax1.text(1.7, -0.55, "bow →", fontsize=9)
    ax1.set_title("hull section M (side view): eqs 16-21", fontsize=10)
    ax1.set(xlim=(-2.4, 3.0), ylim=(-0.9, 1.5), aspect="equal")
    ax1.axis("off")
    # fin
    chord = np.array([[-1.0, 0.0], [1.0, 0.0]])
    d = np.radians(-12)   # trailing edge (aft, -x) up
    rot = np.array([[np.cos(d), -np.sin(d)], [np.sin(d), np.cos(d)]])
    foil = np.array([[1.0, 0], [0.3, 0.12], [-0.6, 0.08], [-1.0, 0], [-0.6, -0.08], [0.3, -0.12]])
    ax2.add_patch(Polygon(foil @ rot.T, fc="#e2efda", ec="0.3"))  # leading edge at +x, trailing edge up
    ax2.plot(*(chord @ rot.T).T, color="0.4", lw=0.6, ls=":")
    ax2.axhline(0, color="0.6", lw=0.6, ls="--")
    ax2.text(-1.25, 0.28, r"$\delta$ (trailing edge up)", fontsize=9)
    ax2.annotate("", xy=(-2.2, 0.7), xytext=(0.0, 0.0), arrowprops=dict(color="C3", **arrow))
    ax2.text(-1.9, 0.75, r"$V_{FR}$: $V_3 \approx -U_0$, $V_4$", color="C3")
    ax2.annotate("", xy=(0.9, -0.8), xytext=(0.9, 0.2), arrowprops=dict(color="k", **arrow))
    ax2.text(1.0, -0.35, r"$L_{FR}$ for $\delta > 0$" + "\n(downward)", fontsize=9)
    ax2.set_title(r"fin R: eqs 22-27, angle of attack $\alpha_{FR} - \delta$", fontsize=10)
    ax2.set(xlim=(-2.6, 2.2), ylim=(-1.0, 1.2), aspect="equal")
    ax2.axis("off")
    fig.suptitle("Figure 1: velocity vectors involved in computing viscous lift and drag (redrawn)", fontsize=11)
    return fig


def fig3_nfd_flowchart():
    """Figure 3 (lost in the OCR), redrawn from the text: the nonlinear frequency-domain simulation.

    Blocks I-XIII as the text names them; the formulas in blocks V, VI, XII and XIII are this
    project's reconstruction (:func:`swathlib.nfd._solve_report`), marked as such.
    """
    fig, ax = plt.subplots(figsize=(10, 8.6), layout="constrained")
    col_a, col_b = 2.2, 7.3
    steps = [
        (col_a, 9.3, "initialization (not shown): sine waves, wave forces $F_{EXT}(\\omega)$,\n"
                     "orbital velocities; $X(t) = 0$, $F_{OLD} = 0$, $X_0 = 0$", "#f2f2f2"),
        (col_a, 8.1, "I  nonlinear forces and moments $F_{NL}(t)$ over one cycle\n"
                     "of the lowest non-zero frequency (lift, drag, controller)", "#fde9d9"),
        (col_a, 7.0, "II  FFT:  $F_{NL}(t) \\rightarrow F_{NL}(\\omega)$", "#dbe9f6"),
        (col_a, 6.0, "III  $F(\\omega) = F_{EXT}(\\omega) + F_{NL}(\\omega)$", "#dbe9f6"),
        (col_a, 4.8, "V  (i = 0) initialize $[\\alpha], [\\beta], [G]$; save $F_0 = F$\n"
                     "reconstructed: $G$ = force sensitivity at $X_0$,\n$\\alpha = (I - GH)^{-1}$, $\\beta = I - \\alpha$", "#e2efda"),
        (col_a, 3.5, "VI  $F'(\\omega) = [\\alpha] F + [\\beta] F_{OLD}$ (reconstructed)", "#e2efda"),
        (col_a, 2.5, "VII  $X(\\omega) = [H(\\omega)]\\, F'(\\omega)$", "#dbe9f6"),
        (col_a, 1.4, "VIII  convergence criteria $\\epsilon(\\omega)$ met?", "#fff2cc"),
        (col_b, 1.4, "IX  $F_{OLD} = F'$", "#dbe9f6"),
        (col_b, 2.6, "X  FFT$^{-1}$:  $X(\\omega), j\\omega X(\\omega) \\rightarrow X(t), \\dot X(t)$", "#dbe9f6"),
        (col_b, 3.9, "XI  i = $i_{MAX}$?  then k = k + 1, i = 0,\n$X_0$ = latest $X$ (restart)", "#fff2cc"),
        (col_b, 5.4, "XII-XIII  (i = 0, k > 0) update $G$ at $X_0$,\n$[\\alpha], [\\beta]$ (reconstructed)", "#e2efda"),
    ]
    for x, y, text, color in steps:
        _box(ax, (x, y), text, w=4.3, h=0.85, color=color)
    for (x0, y0, *_), (x1, y1, *_) in zip(steps[:8], steps[1:8]):
        _arrow(ax, (x0, y0 - 0.43), (x1, y1 + 0.43))
    _arrow(ax, (col_a, 1.4 - 0.43), (col_a, 0.35), "yes: stop")
    _arrow(ax, (col_a + 2.15, 1.4), (col_b - 2.15, 1.4), "no")
    _arrow(ax, (col_b, 1.4 + 0.43), (col_b, 2.6 - 0.43))
    _arrow(ax, (col_b, 2.6 + 0.43), (col_b, 3.9 - 0.43))
    _arrow(ax, (col_b, 3.9 + 0.43), (col_b, 5.4 - 0.43), "i = 0")
    _arrow(ax, (col_b, 5.4 + 0.43), (col_a + 2.15, 8.1), "to block I (next i)")
    ax.text(col_b, 0.55, "inner loop over i, outer loop over k\n(the restart 'was found to speed up convergence significantly')",
            ha="center", fontsize=8.5, color="0.3")
    ax.set(xlim=(-0.1, 9.6), ylim=(0.1, 9.9))
    ax.axis("off")
    ax.set_title("Figure 3: flowchart for the nonlinear frequency domain simulation (redrawn; green: reconstructed)",
                 fontsize=10)
    return fig


_LABELS = {(0, 0): "33", (0, 1): "35", (1, 0): "53", (1, 1): "55"}


def plot_radiation_fit(coeffs, kernel=None, entries=((0, 0), (1, 1)), omega_max=3.0):
    """A(omega) and B(omega) of the frequency-domain model and of the time domain's FIR kernel.

    Markers: the coefficients on the FFT bins (eqs 1-2); line: what the kernel realises,
    ``A_inf + Im K(omega) / omega`` and ``Re K(omega)`` with ``K(omega) = h sum_j K_j e^{-i omega j h}``
    evaluated between the bins too (it passes through every marker to round-off). The title gives the
    largest relative difference on the bins.
    """
    k = timedomain.radiation_kernel(coeffs) if kernel is None else kernel
    fig, axes = plt.subplots(2, len(entries), figsize=(4.2 * len(entries), 6), layout="constrained",
                             squeeze=False)
    on = coeffs.omega <= omega_max
    dense = np.linspace(coeffs.omega[1], coeffs.omega[on][-1], 1200)
    a_fir, b_fir = k.added_mass_and_damping(dense)
    a_bin, b_bin = k.added_mass_and_damping(coeffs.omega)
    for col, (i, j) in enumerate(entries):
        for row, (fd, fir, fir_bin, name) in enumerate(((coeffs.added_mass, a_fir, a_bin, "A"),
                                                        (coeffs.damping, b_fir, b_bin, "B"))):
            ax = axes[row, col]
            ax.plot(coeffs.omega[on][1:], fd[on][1:, i, j], "o", ms=3, label="on the FFT bins")
            ax.plot(dense, fir[:, i, j], "-", lw=1, label="FIR kernel")
            err = np.abs(fir_bin[1:, i, j] - fd[1:, i, j]).max() / max(np.abs(fd[1:, i, j]).max(), 1e-300)
            ax.set_title(f"{name}{_LABELS.get((i, j), f'{i}{j}')}: max rel. diff on bins {err:.1e}", fontsize=9)
            ax.set_xlabel("encounter frequency ω (rad/s)")
            if row == 0:
                ax.axhline(k.added_mass_inf[i, j], color="0.5", ls=":", lw=1, label="A∞")
        axes[0, col].legend(fontsize=7)
    return fig


def plot_radiation_kernel(kernels: dict, entry=(0, 0), t_max=60.0):
    """K(t) of one or more kernels (e.g. ``{'0 kn': k0, '10 kn': k10}``) and their decay over a period.

    Left: K(t) over the first ``t_max`` seconds with the classical retardation function
    ``(2/pi) int B cos(omega t) d omega`` (dashed). Right: ``|K(t)| / max|K|`` on a log scale over the
    whole period; a causal kernel falls to round-off, a non-causal one (forward-speed coefficients
    that break the Kramers-Kronig relations) keeps energy near the end of the period (negative lags
    wrapped round); the legend gives that share of the energy (:meth:`RadiationKernel.anticausal_fraction`).
    Even a causal kernel rings near t = 0 and just before t = T: K jumps from 0 to K(0+) at t = 0,
    and a kernel band-limited to the Nyquist frequency resolves the jump by Gibbs ringing on both
    sides of it (about 1e-4 of the energy on the scenario grid); the non-causal part is what lies
    above that floor.
    """
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.8), layout="constrained")
    i, j = entry
    for name, k in kernels.items():
        sel = k.t <= t_max
        line, = left.plot(k.t[sel], k.K[sel, i, j], lw=1.2, label=f"{name}: FIR kernel")
        left.plot(k.t[sel], k.classical(k.t[sel])[:, i, j], "--", color=line.get_color(), lw=1,
                  label=f"{name}: (2/π)∫B cos ωt dω")
        mag = np.abs(k.K[:, i, j]) / max(np.abs(k.K[:, i, j]).max(), 1e-300)
        right.semilogy(k.t, np.maximum(mag, 1e-16), lw=0.8, color=line.get_color(),
                       label=f"{name}: {100 * k.anticausal_fraction()[i, j]:.2g} % of energy after T/2")
    label = _LABELS.get(entry, f"{i}{j}")
    left.set(xlabel="lag t (s)", ylabel=f"K{label}(t)", title=f"radiation kernel K{label}")
    right.axvline(0.5 * k.t[-1], color="0.5", ls=":", lw=1)
    right.set(xlabel="lag t (s), one period", ylabel="|K| / max |K|", title="decay over the period")
    left.legend(fontsize=7)
    right.legend(fontsize=7)
    return fig


# --------------------------------------------------------------------------------------------------
# Figures 4-13: the scenarios' results (datasets written by ``python -m swathlib run``)
# --------------------------------------------------------------------------------------------------

#: Markers of the three programs, after the report's legend (time domain, NFD, the linear program's triangle).
_STYLE = {
    "time_domain": dict(marker="o", mfc="none", ms=6, ls="none", label="time-domain simulation (ref. 2)"),
    "nfd": dict(marker="x", ms=5, ls="none", label="nonlinear frequency domain (NFD)"),
    "equivalent_linearization": dict(marker="^", mfc="none", ms=6, ls="none", label="equivalent linearization (ref. 3)"),
}
_DOF_UNIT = {"heave": ("heave amplitude (m)", 1.0), "pitch": ("pitch amplitude (deg)", 180.0 / np.pi)}


def _results(datasets):
    """[(label, dataset)] from one dataset, a list, or a dict of label -> dataset."""
    if isinstance(datasets, dict):
        return list(datasets.items())
    if hasattr(datasets, "attrs"):
        datasets = [datasets]
    return [(("with controller" if ds.attrs.get("controller") else "no controller"), ds) for ds in datasets]


def _lowest_wave(ds) -> float:
    w = ds.omega.values[ds.wave_amplitude.values > 0]
    return float(w.min())


def response_figure(datasets, dof: str = "heave", quantity: str = "amplitude", omega_max: float = 2.0,
                    title: str = ""):
    """Amplitude or phase of one DOF against encounter frequency, every program, one or more scenarios.

    Amplitudes are drawn twice: on a linear axis (as the report) and on a log axis, where the
    motion the nonlinear programs find at frequencies with no wave input (below the lowest wave,
    shaded, and between the waves) is visible; equivalent linearization has none there.
    Phases are relative to the wave component at each frequency, so they exist only at the wave bins.
    """
    rows = _results(datasets)
    n_ax = 2 if quantity == "amplitude" else 1
    fig, axes = plt.subplots(n_ax, 1, figsize=(8, 3.3 * n_ax + 0.4), sharex=True, layout="constrained", squeeze=False)
    ylabel, scale = _DOF_UNIT[dof] if quantity == "amplitude" else (f"{dof} phase (deg)", 180.0 / np.pi)
    for j, (label, ds) in enumerate(rows):
        keep = ds.omega.values <= omega_max
        for sim in ds.simulation.values:
            y = ds[quantity].sel(simulation=sim, dof=dof).values[keep] * scale
            if not np.any(np.isfinite(y)):
                continue
            style = dict(_STYLE[str(sim)])
            style["label"] = f"{style['label']}, {label}" if len(rows) > 1 else style["label"]
            if j > 0:
                style.update(color=f"C{3 + list(ds.simulation.values).index(sim)}")
            for ax in axes[:, 0]:
                ax.plot(ds.omega.values[keep], y, **style)
    ds0 = rows[0][1]
    lo = _lowest_wave(ds0)
    for ax in axes[:, 0]:
        ax.axvspan(0, lo, color="0.92", zorder=0)
        ax.axvline(lo, color="0.5", lw=0.8, ls=":")
        ax.set_ylabel(ylabel)
    axes[0, 0].text(lo / 2, 0.97, f"below the lowest\nwave ({lo:g} rad/s)", transform=axes[0, 0].get_xaxis_transform(),
                    ha="center", va="top", fontsize=7.5, color="0.35")
    if quantity == "amplitude":
        axes[1, 0].set_yscale("log")
        top = np.nanmax(ds0[quantity].sel(dof=dof).values) * scale
        axes[1, 0].set_ylim(top * 1e-4, top * 3)
        axes[1, 0].set_ylabel(ylabel + ", log scale")
    axes[-1, 0].set_xlabel("encounter frequency ω (rad/s)")
    axes[0, 0].legend(fontsize=7.5, ncol=1 if len(rows) == 1 else 2)
    axes[0, 0].set_title(title or f"{dof} {quantity}", fontsize=10)
    return fig


def fig4_heave_amplitude(s1, s2=None):
    """Figure 4: heave amplitude for scenarios 1 and 2."""
    return response_figure(_pair(s1, s2), "heave", "amplitude", title="Figure 4: heave amplitude for scenarios 1 and 2")


def fig5_heave_phase(s1, s2=None):
    """Figure 5: heave phase (relative to the wave) for scenarios 1 and 2."""
    return response_figure(_pair(s1, s2), "heave", "phase", title="Figure 5: heave phase for scenarios 1 and 2")


def fig6_pitch_amplitude(s1, s2=None):
    """Figure 6: pitch angle amplitude for scenarios 1 and 2."""
    return response_figure(_pair(s1, s2), "pitch", "amplitude", title="Figure 6: pitch angle amplitude for scenarios 1 and 2")


def fig7_pitch_phase(s1, s2=None):
    """Figure 7: pitch angle phase for scenarios 1 and 2."""
    return response_figure(_pair(s1, s2), "pitch", "phase", title="Figure 7: pitch angle phase for scenarios 1 and 2")


def fig8_heave_amplitude(s3):
    """Figure 8: heave amplitude for scenario 3."""
    return response_figure(s3, "heave", "amplitude", title="Figure 8: heave amplitude for scenario 3")


def fig9_heave_phase(s3):
    """Figure 9: heave phase for scenario 3."""
    return response_figure(s3, "heave", "phase", title="Figure 9: heave phase for scenario 3")


def fig10_pitch_amplitude(s3):
    """Figure 10: pitch angle amplitude for scenario 3."""
    return response_figure(s3, "pitch", "amplitude", title="Figure 10: pitch angle amplitude for scenario 3")


def fig11_pitch_phase(s3):
    """Figure 11: pitch phase angle for scenario 3."""
    return response_figure(s3, "pitch", "phase", title="Figure 11: pitch phase angle for scenario 3")


def _pair(s1, s2):
    return {"scenario 1 (no controller)": s1, "scenario 2 (controller)": s2} if s2 is not None else s1


def fig12_fin_order_and_angle(s2):
    """Figure 12: one cycle of fin order and fin displacement under automatic control (scenario 2)."""
    from .constants import DEG

    fig, ax = plt.subplots(figsize=(8, 3.4), layout="constrained")
    t = s2.time.values
    ax.plot(t, s2.fin_order.values / DEG, color="0.5", lw=1, label="fin order δ_ORD (NFD)")
    ax.plot(t, s2.fin_angle.values / DEG, "C0", lw=1.5, label="fin angle δ (NFD)")
    if "fin_angle_time_domain" in s2:
        ax.plot(t, s2.fin_angle_time_domain.values / DEG, "C1--", lw=1, label="fin angle δ (time domain)")
    gain = s2.attrs.get("gain_rad_per_m_s", float("nan")) / DEG
    ax.set(xlabel="time (s)", ylabel="angle (deg, trailing edge up +)",
           title=f"Figure 12: one cycle of fin order and fin displacement under control (γ = {gain:.3g}°/(m/s))")
    ax.legend(fontsize=8)
    return fig


def fig13_heave_with_and_without_controller(s1, s2):
    """Figure 13: one cycle of heave displacement with and without the controller (NFD)."""
    fig, ax = plt.subplots(figsize=(8, 3.4), layout="constrained")
    ax.plot(s1.time.values, s1.motion.sel(simulation="nfd", dof="heave").values, "k", lw=1, label="without controller")
    ax.plot(s2.time.values, s2.motion.sel(simulation="nfd", dof="heave").values, "C0", lw=1, label="with controller")
    ax.set(xlabel="time (s)", ylabel="heave Z0 (m)",
           title="Figure 13: one cycle of heave displacement with and without controller")
    ax.legend(fontsize=8)
    return fig
