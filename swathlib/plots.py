"""Figures: one function per figure of the report (Figs 1-14) and of the book.

Every function takes data (or computes it from swathlib) and returns a matplotlib Figure; none
writes files. Units on the axes are those a seakeeping engineer reads (m, deg, rad/s).
"""
from __future__ import annotations

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

from . import report, seaway, timedomain

__all__ = ["fig14_spectra", "save_figure", "readme_figure", "sine_wave_approximation", "encounter_mapping",
           "fig2_controller_flowchart", "controller_response", "tustin_step_response",
           "fig1_velocity_vectors", "fig3_nfd_flowchart", "plot_radiation_fit", "plot_radiation_kernel",
           "response_figure", "fig4_heave_amplitude", "fig5_heave_phase", "fig6_pitch_amplitude",
           "fig7_pitch_phase", "fig8_heave_amplitude", "fig9_heave_phase", "fig10_pitch_amplitude",
           "fig11_pitch_phase", "fig12_fin_order_and_angle", "fig13_heave_with_and_without_controller",
           "transfer_functions", "angle_of_attack_printed_vs_used", "lift_drag_laws", "force_along_hull",
           "damping_comparison", "loop_gain_by_frequency", "convergence_histories", "nfd_spectrum",
           "hull_mesh", "hydro_coefficients", "eqlin_discrepancy_spread", "convergence_map",
           "loop_gain_boundary", "ensemble_spectra", "ensemble_discrepancy", "ensemble_significant",
           "sweep_scaling"]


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


# --------------------------------------------------------------------------------------------------
# The theory chapters of the book: equations of motion (eqs 1-15), nonlinear forces (eqs 16-27) and
# the NFD solver (eqs 28-33). Every function takes the library's own objects (a hydrodynamic database,
# a scenario Problem and an NFD result, duck-typed) and returns a Figure.
# --------------------------------------------------------------------------------------------------


_H_PANELS = (((0, 0), "H33", "m/N"), ((0, 1), "H35", "m/(N m)"), ((1, 0), "H53", "rad/N"), ((1, 1), "H55", "rad/(N m)"))


def transfer_functions(ds, speeds=(0.0, 10.0), *, reference=(), omega_max: float = 2.0, convention: str = "report"):
    """|H| and phase of H33, H35, H53, H55 (eqs 7-10) against encounter frequency, one line per speed.

    ``ds`` is the hydrodynamic database (:func:`swathlib.hydro.load`). Speeds other than the stored 0 and
    10 kn use the database's own forward-speed model at that speed (see :func:`swathlib.hydro.at_speed`);
    ``reference`` speeds are drawn thin and grey for comparison (e.g. the stored ones under a slider).
    Dotted and dash-dotted lines: the uncoupled heave and pitch natural frequencies
    (:func:`swathlib.hydro.natural_frequencies`). ``convention``: ``'report'`` (eqs 7-10, e^{-j omega t})
    or ``'numpy'`` (the conjugate, e^{+i omega t}): the magnitudes agree, the phases change sign.
    """
    from . import hydro, linear

    fig, axes = plt.subplots(2, 4, figsize=(12, 5.2), sharex=True, layout="constrained")
    om = ds.omega.values
    keep = (om > 0) & (om <= omega_max)
    curves = [(s, True) for s in reference] + [(s, False) for s in speeds]
    for n, (s, is_ref) in enumerate(curves):
        one = hydro.at_speed(ds, s)
        H = linear.transfer_matrix(linear.Coefficients.from_hydro(one, float(s)), convention)
        wn = hydro.natural_frequencies(one, float(s))
        stored = float(s) in [float(v) for v in ds.speed_knots.values]
        color = "0.6" if is_ref else f"C{n - len(reference)}"
        style = dict(color=color, lw=0.9 if is_ref else 1.6, ls=("--", ":", "-.")[n % 3] if is_ref else "-")
        label = f"{s:g} kn" + ("" if stored else " (STF speed terms)") + (" (reference)" if is_ref else "")
        for col, ((i, j), name, unit) in enumerate(_H_PANELS):
            axes[0, col].semilogy(om[keep], np.abs(H[keep, i, j]), label=label, **style)
            axes[1, col].plot(om[keep], np.degrees(np.angle(H[keep, i, j])), **style)
            for row in (0, 1):
                if not is_ref:
                    axes[row, col].axvline(wn["Heave"], color=color, lw=0.8, ls=":")
                    axes[row, col].axvline(wn["Pitch"], color=color, lw=0.8, ls="-.")
        if not is_ref:
            axes[0, 0].plot([], [], color=color, lw=0.8, ls=":", label=f"ω_n heave {wn['Heave']:.3f} rad/s")
            axes[0, 0].plot([], [], color=color, lw=0.8, ls="-.", label=f"ω_n pitch {wn['Pitch']:.3f} rad/s")
    for col, ((i, j), name, unit) in enumerate(_H_PANELS):
        axes[0, col].set(title=f"|{name}| ({unit})", ylabel=f"|{name}| ({unit})")
        axes[1, col].set(ylabel=f"phase of {name} (deg)", xlabel="encounter frequency ω (rad/s)",
                         ylim=(-190, 190), yticks=[-180, -90, 0, 90, 180])
    axes[0, 0].legend(fontsize=7, loc="lower left")
    sign = "e^{-jωt}, eqs 7-10" if convention == "report" else "e^{+iωt}, numpy"
    fig.suptitle(f"Transfer functions of the reconstructed SWATH 6A ({sign} convention)", fontsize=11)
    return fig


def angle_of_attack_printed_vs_used(speed_knots: float = 10.0, v_normal_max: float = 2.0):
    """The angle of attack and the lift it gives, as printed (eqs 21, 27) and as swathlib uses it.

    Steady forward motion at ``speed_knots``: the axial velocity is V1 = V3 = -U0 and the normal one
    V2 = V4 is swept. Printed: eq. 21 ``tan^-1(V2/V1)`` and eq. 27 ``tan^-1(V3/V4)``, and eq. 27 with the
    typo corrected, ``tan^-1(V4/V3)`` (the form of eq. 21). Used: ``atan2(V_normal, -V_axial)``
    (:func:`swathlib.forces.angle_of_attack`). Middle and right: the hull-section lift of eq. 16 and the
    fin lift of eq. 22 per unit area with each angle. A damping force has the sign of V_normal (water
    moving up past the element pushes it up, against the element's downward motion).
    """
    from . import forces
    from .constants import KNOT, RHO

    u0 = speed_knots * KNOT
    vn = np.linspace(-v_normal_max, v_normal_max, 801)
    va = np.full_like(vn, -u0)
    v2 = va**2 + vn**2
    with np.errstate(divide="ignore", invalid="ignore"):
        printed = {"eq 21 as printed, tan⁻¹(V2/V1)": np.arctan(vn / va),
                   "eq 27 as printed, tan⁻¹(V3/V4)": np.arctan(va / vn),
                   "eq 27 corrected, tan⁻¹(V4/V3)": np.arctan(vn / va)}
    used = forces.angle_of_attack(va, vn)
    fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(12, 3.8), layout="constrained")
    for (label, a), style in zip(printed.items(), ("C3-", "C1-", "C3:")):
        ax1.plot(vn, np.degrees(a), style, lw=2.4 if "21" in label else 1.2, label=label)
    ax1.plot(vn, np.degrees(used), "k-", lw=1.2, label="used: atan2(V_normal, −V_axial)")
    ax1.set(xlabel="normal velocity V2 = V4 (m/s)", ylabel="angle of attack α (deg)",
            title=f"α at U0 = {speed_knots:g} kn (V1 = V3 = −U0)")
    ax1.legend(fontsize=7)
    hull_used, _ = forces.hull_section_forces(va, vn, 1.0)
    a21 = printed["eq 21 as printed, tan⁻¹(V2/V1)"]
    ax2.plot(vn, 0.5 * RHO * v2 * 0.07 * np.sin(a21) * np.abs(np.cos(a21)), "C3-", label="eq 21 as printed: anti-damping")
    ax2.plot(vn, hull_used, "k-", label="used: damping")
    ax2.set(xlabel="normal velocity V2 (m/s)", ylabel="lift per unit area L_BM / A_PBM (N/m²)",
            title="hull section, eq. 16 (a0 = 0.07)")
    ax2.legend(fontsize=7)
    fin_used, _ = forces.fin_forces(va, vn, 1.0, 4.38)
    for (label, a), style in zip(list(printed.items())[1:], ("C1-", "C3:")):
        ax3.plot(vn, 0.5 * RHO * v2 * 4.38 * np.sin(a), style, label=label)
    ax3.plot(vn, fin_used, "k-", label="used: damping")
    ax3.set(xlabel="normal velocity V4 (m/s)", ylabel="lift per unit area L_FR / A_FR (N/m²)",
            title="forward fin, eq. 22 (C_Lα = 4.38)")
    ax3.legend(fontsize=7)
    for ax in (ax1, ax2, ax3):
        ax.axhline(0, color="0.7", lw=0.6)
        ax.axvline(0, color="0.7", lw=0.6)
    return fig


def _element_angles(problem, result):
    """Angle of attack (rad) at every element over the period of an NFD solution, (n_elements, nt).

    Relative velocities of eqs 18-19 (reconstructed) and 24-25 with the wave orbital velocities of
    :func:`swathlib.seaway.orbital_velocity` at each element; the fin deflection is not included.
    """
    from . import forces, seaway
    from .constants import KNOT

    model = problem.force
    el, w, t = model.elements, model.waves, model.t
    kn = model.speed / KNOT
    ux, uz = np.zeros((len(el), t.size)), np.zeros((len(el), t.size))
    if w is not None:
        for e in range(len(el)):
            ux[e], uz[e] = seaway.orbital_velocity(t, w.amplitude, w.omega_e, w.phase, float(el.x[e]), float(el.z[e]), kn)
    x, v = np.asarray(result.x), np.asarray(result.v)
    va, vn = forces.relative_velocity(el.x[:, None], model.speed, v[0], x[1], v[1], ux, uz)
    return forces.angle_of_attack(va, vn)


def lift_drag_laws(cases=None):
    """Lift and cross-flow drag against the angle of attack (eqs 16-17, 22-23), per unit ``1/2 rho V^2 A``.

    Left: a hull section (a0 = 0.07, C_DBM = 0.5); right: the fins (C_LFRα = 4.38 forward, 3.4 aft,
    C_DFR = 1.2); the report's coefficients. ``cases`` (label -> (problem, nfd_result)) adds a lower row:
    the distribution of the angle of attack met over the period at the hull sections and at the fins
    (:func:`_element_angles`), i.e. where on these curves the craft works.
    """
    alpha = np.linspace(-180, 180, 721)
    a = np.radians(alpha)
    rows = 1 if not cases else 2
    fig, axes = plt.subplots(rows, 2, figsize=(10, 3.6 * rows), layout="constrained", squeeze=False, sharex="col")
    ax1, ax2 = axes[0]
    ax1.plot(alpha, 0.07 * np.sin(a) * np.abs(np.cos(a)), "C0", label="lift, eq. 16: a0 sin α |cos α|")
    ax1.plot(alpha, 0.5 * np.sin(a) * np.abs(np.sin(a)), "C1", label="drag, eq. 17: C_D sin α |sin α|")
    ax1.set(ylabel="force / (½ρV²A)", title="hull section M")
    ax2.plot(alpha, 4.38 * np.sin(a), "C0", label="lift, eq. 22: C_Lα sin α, forward fins")
    ax2.plot(alpha, 3.4 * np.sin(a), "C0--", label="lift, eq. 22: aft fins")
    ax2.plot(alpha, 4.38 * a, "C0:", lw=0.8, label="C_Lα α (small angle)")
    ax2.plot(alpha, 1.2 * np.sin(a) * np.abs(np.sin(a)), "C1", label="drag, eq. 23: C_D sin α |sin α|")
    ax2.set(ylabel="force / (½ρV²A)", title="fin R", ylim=(-5, 5))
    for ax in (ax1, ax2):
        ax.axhline(0, color="0.7", lw=0.6)
        ax.set_xticks(np.arange(-180, 181, 45))
        ax.legend(fontsize=7)
    if cases:
        bins = np.linspace(-180, 180, 73)
        for n, (label, (problem, result)) in enumerate(cases.items()):
            ang = np.degrees(_element_angles(problem, result))
            fin = problem.force.elements.is_fin
            for ax, sel in ((axes[1, 0], ~fin), (axes[1, 1], fin)):
                ax.hist(ang[sel].ravel(), bins=bins, density=True, histtype="step", color=f"C{n + 2}", lw=1.4,
                        label=f"{label}: {np.mean(np.abs(ang[sel]) < 10) * 100:.0f} % within ±10°")
        for ax, what in ((axes[1, 0], "hull sections"), (axes[1, 1], "fins")):
            ax.set(xlabel="angle of attack α (deg)", ylabel="probability density (1/deg)", yscale="log",
                   title=f"angles met over the period at the {what}")
            ax.legend(fontsize=7)
    else:
        for ax in (ax1, ax2):
            ax.set_xlabel("angle of attack α (deg)")
    return fig


def force_along_hull(problem, result, speed_knots=None, *, ylim=None, bar_limits=None):
    """Where along the craft the viscous force comes from: rms over the period, element by element.

    The force model of ``problem`` (eqs 16-27, :meth:`swathlib.forces.ViscousForces.breakdown`) on the
    motion of the NFD ``result``. ``speed_knots`` evaluates the same elements, waves and motion at another
    forward speed U0 (only U0 in eqs 18-19, 24-25 changes; the zero-speed rule of the fins applies at 0).
    Left: rms vertical lift, drag and their sum per hull section (both hulls at one x) and per fin pair.
    Right: rms of the heave force and of the pitch moment of each group (lift, drag; hulls, fins) and of all.
    ``ylim`` (kN) and ``bar_limits`` (kN, MN m) fix the axes, e.g. for the frames of a slider.
    """
    from . import forces
    from .constants import KNOT

    model = problem.force
    if speed_knots is not None:
        model = forces.ViscousForces(model.elements, model.waves, float(speed_knots) * KNOT, model.t)
    kn = model.speed / KNOT
    el = model.elements
    b = model.breakdown(model.t, result.x, result.v)
    rms = lambda y: np.sqrt(np.mean(np.asarray(y) ** 2, axis=-1))   # noqa: E731
    fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(12, 3.9), layout="constrained", width_ratios=(2.2, 1, 1))
    for sel, marker, what in ((~el.is_fin, ".", "hull sections (both hulls)"), (el.is_fin, "o", "fins (pair)")):
        xs = np.unique(np.round(el.x[sel], 6))
        group = lambda f: np.array([f[sel][np.isclose(el.x[sel], x)].sum(axis=0) for x in xs])   # noqa: E731
        for part, color, name in ((b.lift, "C0", "lift"), (b.drag, "C1", "drag"), (b.total, "k", "lift + drag")):
            y = rms(group(part))
            ls = "-" if marker == "." else "none"
            ax1.plot(xs, np.where(y > 0, y, np.nan) / 1e3, marker=marker, ls=ls, color=color, ms=4 if ls == "-" else 7,
                     mfc="none" if name == "drag" else color, label=f"{name}, {what}")
    ax1.set(xlabel="x along the craft (m, bow +)", ylabel="rms vertical force (kN)", yscale="log",
            title=f"viscous force along the craft, U0 = {kn:g} kn")
    if ylim is not None:
        ax1.set_ylim(*ylim)
    ax1.legend(fontsize=6.5, ncol=2, loc="lower center")
    labels, heave, pitch = [], [], []
    for sel, where in ((~el.is_fin, "hulls"), (el.is_fin, "fins")):
        for part, what in ((b.lift, "lift"), (b.drag, "drag")):
            labels.append(f"{where} {what}")
            heave.append(rms(part[sel].sum(axis=0)))
            pitch.append(rms(-(el.x[sel, None] * part[sel]).sum(axis=0)))
    labels.append("all")
    heave.append(rms(b.total.sum(axis=0)))
    pitch.append(rms(-(el.x[:, None] * b.total).sum(axis=0)))
    colors = ["C0", "C1", "C0", "C1", "k"]
    ax2.barh(labels, np.array(heave) / 1e3, color=colors, hatch=["", "", "//", "//", ""], alpha=0.8)
    ax2.set(xlabel="rms heave force (kN)", title="heave force F_NL")
    ax3.barh(labels, np.array(pitch) / 1e6, color=colors, hatch=["", "", "//", "//", ""], alpha=0.8)
    ax3.set(xlabel="rms pitch moment (MN m)", title="pitch moment T_NL")
    ax3.set_yticklabels([])
    if bar_limits is not None:
        ax2.set_xlim(0, bar_limits[0])
        ax3.set_xlim(0, bar_limits[1])
    return fig


def _linear_motion(problem):
    """The report's first motion vector H F_EXT (eq. 33 with F_NL = 0), (n, 2)."""
    return np.einsum("...nij,...nj->...ni", problem.H, problem.f_ext)


def damping_comparison(problem, result=None, omega_max: float = 2.0):
    """Radiation damping B33, B55 against the linear damping of the viscous forces.

    Lines: the radiation damping of the hydrodynamic database on the FFT bins (eqs 1-2). Horizontal:
    the small-angle lift damping of :func:`swathlib.forces.small_angle_damping` (zero at 0 kn) and the
    damping of all viscous forces linearized about the motion (``-d<f>/dv`` of
    :func:`swathlib.nfd.tangent_linearization`, at the NFD ``result`` or at H F_EXT). The legend gives their
    ratio to the radiation damping at the peak of |H33| and |H55|, roughly the loop gain of eq. 33 there.
    """
    from . import forces, nfd
    from .constants import KNOT

    c, el = problem.coefficients, problem.force.elements
    speed = problem.force.speed
    om = c.omega
    X = _linear_motion(problem) if result is None else result.X
    G = nfd.tangent_linearization(om, problem.force, X)
    b_tan = -G[1].imag / om[1]                               # G = Jx + i omega Jv: Jv = Im G / omega
    b_lift = forces.small_angle_damping(el, speed)
    keep = (om > 0) & (om <= omega_max)
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.6), layout="constrained")
    for ax, i, name, unit in ((axes[0], 0, "B33", "N s/m"), (axes[1], 1, "B55", "N m s/rad")):
        k = int(np.argmax(np.abs(problem.H[1:, i, i]))) + 1
        brad = c.damping[k, i, i]
        ax.semilogy(om[keep], np.abs(c.damping[keep, i, i]), "C0", label=f"radiation {name}(ω), database")
        ax.axvline(om[k], color="0.6", ls=":", lw=0.8)
        ax.axhline(b_tan[i, i], color="C3", label=f"all viscous forces, linearized: {b_tan[i, i] / brad:.3g} × radiation")
        if b_lift[i, i] > 0:
            ax.axhline(b_lift[i, i], color="C2", ls="--",
                       label=f"small-angle lift (eqs 16, 22): {b_lift[i, i] / brad:.3g} × radiation")
        ax.set(xlabel="encounter frequency ω (rad/s)", ylabel=f"{name} ({unit})",
               title=f"{name}; ratios at the peak of |H{name[1:]}| (ω = {om[k]:.3f} rad/s)")
        ax.legend(fontsize=7)
    fig.suptitle(f"Linear damping at U0 = {speed / KNOT:.3g} kn", fontsize=10)
    return fig


def loop_gain_by_frequency(cases, omega_max: float = 3.0):
    """Per-bin loop gain of the plain iteration (eq. 33): the spectral radius of H(ω) G(ω).

    ``cases``: label -> (problem, X), X the motion (n, 2) about which the force is linearized
    (:func:`swathlib.nfd.tangent_linearization`), e.g. an NFD solution's ``X``. Dashed: the small-angle
    lift alone (:func:`swathlib.forces.small_angle_force_matrix`), where it is not zero. Dots: the wave
    bins. Eq. 33 can converge only where the curve is below 1 (:func:`swathlib.nfd.loop_gain` is the
    maximum).
    """
    from . import forces, nfd

    fig, ax = plt.subplots(figsize=(8, 3.8), layout="constrained")
    for n, (label, (problem, X)) in enumerate(cases.items()):
        om = problem.grid.omega
        keep = om <= omega_max
        G = nfd.tangent_linearization(om, problem.force, X)
        rho = np.abs(np.linalg.eigvals(problem.H @ G)).max(axis=-1)
        line, = ax.semilogy(om[keep], rho[keep], color=f"C{n}",
                            label=f"{label}: tangent, max {nfd.loop_gain(problem.H, G):.3g}")
        wave = np.abs(problem.wave) > 0
        ax.plot(om[wave & keep], rho[wave & keep], "o", color=line.get_color(), ms=3.5)
        Gs = forces.small_angle_force_matrix(problem.force.elements, problem.force.speed, om)
        if np.any(Gs != 0):
            rs = np.abs(np.linalg.eigvals(problem.H @ Gs)).max(axis=-1)
            ax.semilogy(om[keep], rs[keep], "--", color=line.get_color(), lw=1,
                        label=f"{label}: small-angle lift only, max {rs.max():.3g}")
    ax.axhline(1, color="k", lw=0.8)
    ax.text(omega_max, 1.1, "eq. 33 converges only below 1 ", ha="right", va="bottom", fontsize=8)
    ax.plot([], [], "o", color="0.4", ms=3.5, label="wave bins")
    ax.set(xlabel="encounter frequency ω (rad/s)", ylabel="spectral radius of H(ω) G(ω)",
           title="Loop gain of the plain iteration (eq. 33), force linearized per bin")
    ax.legend(fontsize=7)
    return fig


def _plain_iteration_growth(problem, n_max: int = 12):
    """||X^N|| per DOF of eq. 33 iterated as printed from H F_EXT, until it overflows: (m, 2)."""
    from .spectral import to_freq, to_time

    om, H, f_ext, force = problem.grid.omega, problem.H, problem.f_ext, problem.force
    n_time, X, norms = 2 * (om.size - 1), _linear_motion(problem), []
    t = np.arange(n_time) * (2 * np.pi / om[1] / n_time)
    with np.errstate(all="ignore"):
        for _ in range(n_max):
            norms.append(np.linalg.norm(X, axis=0))
            if not np.all(np.isfinite(norms[-1])) or norms[-1].max() > 1e30:
                break
            x, v = to_time(X.T, n_time), to_time((1j * om[:, None] * X).T, n_time)
            X = np.einsum("nij,nj->ni", H, f_ext + to_freq(force(t, x, v)).T)    # eq. 33
    return np.array(norms)


def convergence_histories(cases, methods=None, tol: float = 1e-8, *, split_fixed_point: bool = True):
    """Residual history of every NFD method on each problem, and how the plain iteration fails.

    ``cases``: label -> problem (``grid``, ``H``, ``f_ext``, ``force``, as :func:`swathlib.scenarios.build`
    makes). Top row: the residual of eq. 28 (:func:`swathlib.nfd.residual_norm`) per iteration of each
    method of :func:`swathlib.nfd.solve`; a cross marks where a method raised
    :class:`swathlib.nfd.ConvergenceError`. With ``split_fixed_point`` also the plain iteration of the
    split form, ``method='fixed_point'`` with ``G`` the tangent linearization at H F_EXT. The legend gives
    iterations and calls of the force. Bottom row: ``||X^N||`` of eq. 33 iterated as printed, relative to
    the first iterate, per DOF, until it overflows.
    """
    from . import nfd

    methods = nfd.METHODS if methods is None else methods
    fig, axes = plt.subplots(2, len(cases), figsize=(5.6 * len(cases), 7), layout="constrained", squeeze=False,
                             height_ratios=(1.6, 1))
    for col, (label, p) in enumerate(cases.items()):
        ax = axes[0, col]
        runs = [(m, m, None) for m in methods]
        if split_fixed_point:
            G = nfd.tangent_linearization(p.grid.omega, p.force, _linear_motion(p))
            runs.append(("fixed_point with the split G", "fixed_point", G))
        for n, (name, m, G) in enumerate(runs):
            try:
                r = nfd.solve(p.grid.omega, p.H, p.f_ext, p.force, method=m, G=G, tol=tol)
                res, how = r.residuals, f"{r.iterations} iterations, {r.n_force_calls} force calls"
                ax.semilogy(np.arange(res.size), res, "-o", color=f"C{n}", ms=3, label=f"{name}: {how}")
            except nfd.ConvergenceError as e:
                res = e.residuals
                ax.semilogy(np.arange(res.size), res, "-", color=f"C{n}", label=f"{name}: fails at iteration {e.iteration}")
                ax.semilogy([res.size - 1], [res[-1]], "x", color=f"C{n}", ms=10, mew=2)
        ax.axhline(tol, color="0.5", ls=":", lw=1)
        ax.text(0, tol, f" tol = {tol:g}", va="bottom", fontsize=7, color="0.4")
        ax.set(xlabel="iteration (Newton iterations for newton_krylov)", ylabel="residual of eq. 28",
               title=f"{label}: convergence of each method")
        ax.legend(fontsize=7)
        g = _plain_iteration_growth(p)
        ax = axes[1, col]
        for j, dof in enumerate(("heave", "pitch")):
            ax.semilogy(np.arange(len(g)), g[:, j] / g[0, j], "-o", ms=3, label=dof)
        ax.set(xlabel="iteration N of eq. 33 (as printed)", ylabel="‖X^N‖ / ‖X^0‖",
               title=f"{label}: eq. 33 iterated as printed")
        ax.legend(fontsize=7)
    return fig


def _bin_classes(wave, n_bins):
    """Masks of the wave bins, the other odd bins, the other even bins (k > 0) and the mean (k = 0)."""
    k = np.arange(n_bins)
    w = np.abs(np.asarray(wave)) > 0
    return {"wave bins": w, "odd bins, no wave": ~w & (k % 2 == 1), "even bins, no wave": ~w & (k % 2 == 0) & (k > 0),
            "mean (ω = 0)": k == 0}


def nfd_spectrum(problem, result, omega_max: float = 4.0):
    """Amplitude spectrum of an NFD solution with its bins classed: wave, odd and even non-wave, mean.

    On the report's grid (d_omega = 0.0425 rad/s) the waves sit at odd bins 0.0425 (9 + 2i). An odd force
    law (v|v|, sin α |cos α|) couples odd numbers of components, omega_i + omega_j - omega_k, onto odd bins;
    products of two components (mixed terms such as |V1| V2 at forward speed) land on even bins: sums,
    differences 0.085 k and the mean. The legend gives each class's share of the mean square (|X_k|^2 / 2
    for k > 0, X_0^2 for the mean), the text box the share below the lowest wave frequency (shaded).
    """
    X = np.asarray(result.X)
    om = problem.grid.omega
    classes = _bin_classes(problem.wave, om.size)
    ms = np.abs(X) ** 2 / 2
    ms[0] = np.abs(X[0]) ** 2
    total = ms.sum(axis=0)
    lo = om[classes["wave bins"]].min()
    keep = om <= omega_max
    fig, axes = plt.subplots(2, 1, figsize=(9, 6.4), sharex=True, layout="constrained")
    styles = {"wave bins": dict(marker="o", color="C0", ms=5), "odd bins, no wave": dict(marker="^", color="C1", ms=4),
              "even bins, no wave": dict(marker="s", color="C2", ms=3.5), "mean (ω = 0)": dict(marker="*", color="C3", ms=9)}
    below = om < lo
    for j, (ax, dof, scale, unit) in enumerate(((axes[0], "heave", 1.0, "m"), (axes[1], "pitch", 180 / np.pi, "deg"))):
        ax.axvspan(0, lo, color="0.92", zorder=0)
        ax.semilogy(om[keep], np.abs(X[keep, j]) * scale, "-", color="0.8", lw=0.6, zorder=1)
        for name, mask in classes.items():
            sel = mask & keep
            share = 100 * ms[mask, j].sum() / total[j]
            ax.semilogy(om[sel], np.abs(X[sel, j]) * scale, ls="none", label=f"{name}: {share:.3g} % of the mean square",
                        **styles[name])
        odd, even = classes["odd bins, no wave"], classes["even bins, no wave"] | classes["mean (ω = 0)"]
        ax.text(0.99, 0.96, f"below the lowest wave ({lo:g} rad/s): {100 * ms[below, j].sum() / total[j]:.3g} %\n"
                f"  odd bins {100 * ms[below & odd, j].sum() / total[j]:.3g} %, even bins and mean "
                f"{100 * ms[below & even, j].sum() / total[j]:.3g} %", transform=ax.transAxes, ha="right", va="top",
                fontsize=8, bbox=dict(fc="white", ec="0.7"))
        top = np.nanmax(np.abs(X[:, j])) * scale
        ax.set(ylabel=f"{dof} amplitude ({unit})", ylim=(top * 1e-6, top * 8))
        ax.legend(fontsize=7, loc="lower right")
    axes[1].set_xlabel("encounter frequency ω (rad/s)")
    axes[0].set_title(f"NFD spectrum by bin class (Δω = {om[1]:.4g} rad/s; shaded: below the lowest wave)", fontsize=10)
    return fig


# --------------------------------------------------------------------------------------------------
# The reconstructed craft (book chapter 4)
# --------------------------------------------------------------------------------------------------

def hull_mesh(g, panel_size: float = 1.4, craft=None):
    """A 3-D picture of the Capytaine panel mesh of the reconstructed SWATH (both hulls and struts),
    with the fins (from the craft description) and the mean free surface."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    from . import craft as craft_mod
    from . import hull

    m = hull.mesh(g, panel_size, symmetric=False)
    verts = np.asarray(m.vertices)[np.asarray(m.faces)]
    fig = plt.figure(figsize=(10, 6))
    ax = fig.add_subplot(projection="3d")
    fig.subplots_adjust(left=0, right=1, bottom=0, top=0.95)
    ax.add_collection3d(Poly3DCollection(verts, facecolor="#9db7d5", edgecolor="0.35", linewidths=0.15, alpha=0.9))
    c = craft or craft_mod.load()
    ax.scatter(c["fins.x"], c["fins.y"], c["fins.z"], color="C3", s=30, depthshade=False, label="fins (assumed positions)")
    half = g.length / 2 + 5
    xx, yy = np.meshgrid([-half, half], [-g.separation, g.separation])
    ax.plot_surface(xx, yy, 0 * xx, color="C0", alpha=0.08)
    ax.set(xlabel="x (m, bow +)", ylabel="y (m, port +)", zlabel="z (m)", xlim=(-half, half),
           ylim=(-g.separation, g.separation), zlim=(-12, 4))
    ax.set_box_aspect((2 * half, 2 * g.separation, 2.5 * 16), zoom=1.25)   # depth exaggerated 2.5 times
    ax.view_init(elev=24, azim=-58)
    ax.set_title(f"Panel mesh of the reconstructed SWATH 6A ({len(m.faces)} panels of about {panel_size:g} m; depth x 2.5)", fontsize=10)
    ax.legend(fontsize=8, loc="upper left")
    return fig


def hydro_coefficients(ds, omega_max: float = 3.0):
    """Added mass and damping A33, A55, B33, B55 (and the couplings) at 0 and 10 kn, from the database.

    Solid: the stored coefficients (10 kn with strip-theory speed corrections); dashed: Capytaine's
    approximate forward-speed radiation solve at 10 kn, kept in the database for comparison only.
    """
    fig, axes = plt.subplots(2, 4, figsize=(12, 5.2), sharex=True, layout="constrained")
    om = ds.omega.values
    keep = (om > 0) & (om <= omega_max)
    pairs = [("Heave", "Heave", "33"), ("Heave", "Pitch", "35"), ("Pitch", "Heave", "53"), ("Pitch", "Pitch", "55")]
    for j, (i_dof, r_dof, lab) in enumerate(pairs):
        for row, (name, sym) in enumerate((("added_mass", "A"), ("radiation_damping", "B"))):
            ax = axes[row, j]
            for s, color in ((0.0, "C0"), (10.0, "C3")):
                y = ds[name].sel(speed_knots=s, influenced_dof=i_dof, radiating_dof=r_dof).values[keep]
                ax.plot(om[keep], y, color=color, label=f"{s:g} kn")
            alt = f"{name}_capytaine_forward_speed"
            if alt in ds:
                sel = ds[alt].sel(influenced_dof=i_dof, radiating_dof=r_dof)
                if "speed_knots" in sel.dims:
                    sel = sel.sel(speed_knots=10.0)
                ax.plot(om[keep], sel.values[keep], "C3--", lw=0.9, label="10 kn, Capytaine forward speed")
            ax.set_title(f"{sym}{lab}", fontsize=10)
            ax.axhline(0, color="0.7", lw=0.5)
    for ax in axes[1]:
        ax.set_xlabel("encounter frequency ω (rad/s)")
    axes[0, 0].set_ylabel("added mass (kg, kg m, kg m²)")
    axes[1, 0].set_ylabel("damping (kg/s, ...)")
    axes[0, 0].legend(fontsize=7)
    return fig


def eqlin_discrepancy_spread(spreads: dict, report_values=None):
    """The equivalent-linearization discrepancy at heave resonance over random-phase seeds, per scenario,
    beside the report's single numbers (11 % at 10 kn, 35 % at 0 kn).

    ``spreads``: {scenario name: sequence of discrepancies in per cent}.
    """
    report_values = report_values or {k: 100 * v for k, v in report.EQLIN_DISCREPANCY.items()}
    fig, ax = plt.subplots(figsize=(8, 3.4), layout="constrained")
    for i, (name, values) in enumerate(spreads.items()):
        v = np.asarray(values, dtype=float)
        ax.hist(v, bins=12, alpha=0.5, color=f"C{i}", label=f"{name}: {len(v)} seeds, mean {v.mean():.1f} %")
        if name in report_values:
            ax.axvline(report_values[name], color=f"C{i}", lw=2, ls="--", label=f"{name}: the report ({report_values[name]:g} %)")
    ax.set(xlabel="|A_EL − A_NFD| / A_NFD at heave resonance (%)", ylabel="number of seeds",
           title="Equivalent linearization against NFD: one seed or many")
    ax.legend(fontsize=8)
    return fig


# --------------------------------------------------------------------------------------------------
# Studies beyond the report (book chapter 12, datasets of swathlib.study)
# --------------------------------------------------------------------------------------------------


def convergence_map(ds, *, speed_knots=10.0, gain=0.0, methods=None):
    """Iterations of each NFD method (or "div." where it raised) over H1/3 and drag scale, one panel
    per method, at one speed and controller gain (units of gamma) of a :func:`swathlib.study.convergence_map`."""
    methods = list(methods or ds.nfd_method.values)
    sub = ds.sel(speed_knots=speed_knots, gain=gain)
    fig, axes = plt.subplots(1, len(methods), figsize=(3.0 * len(methods), 3.2), layout="constrained",
                             sharey=True)
    vmax = float(sub.iterations.where(sub.converged == 1).max())
    for ax, m in zip(np.atleast_1d(axes), methods):
        it = sub.iterations.sel(nfd_method=m).transpose("drag_scale", "h13").values.astype(float)
        ok = sub.converged.sel(nfd_method=m).transpose("drag_scale", "h13").values.astype(bool)
        im = ax.imshow(np.where(ok, it, np.nan), origin="lower", cmap="viridis", vmin=0, vmax=vmax, aspect="auto")
        for (j, i), v in np.ndenumerate(it):
            ax.text(i, j, f"{int(v)}" if ok[j, i] else "div.", ha="center", va="center", fontsize=7,
                    color=("w" if v < 0.6 * vmax else "k") if ok[j, i] else "C3")
        ax.set_xticks(range(sub.sizes["h13"]), [f"{h:g}" for h in sub.h13.values])
        ax.set_yticks(range(sub.sizes["drag_scale"]), [f"{d:g}" for d in sub.drag_scale.values])
        ax.set(title=m, xlabel="H1/3 (m)")
    np.atleast_1d(axes)[0].set_ylabel("drag scale")
    fig.colorbar(im, ax=axes, label="iterations", shrink=0.8)
    fig.suptitle(f"NFD convergence at {speed_knots:g} kn, gain {gain:g} γ (\"div.\": raised ConvergenceError)")
    return fig


def loop_gain_boundary(ds):
    """Plain fixed-point iteration against the loop gain rho of every map point: converged points
    below rho = 1, diverged above, the measured boundary against the prediction."""
    rho = ds.loop_gain.values.ravel()
    fp = ds.sel(nfd_method="fixed_point")
    ok = fp.converged.values.ravel().astype(bool)
    it = fp.iterations.values.ravel()
    fig, ax = plt.subplots(figsize=(7, 3.6), layout="constrained")
    ax.scatter(rho[ok], it[ok], marker="o", color="C2", label="fixed point converged (iterations)")
    ax.scatter(rho[~ok], it[~ok], marker="x", color="C3", label="fixed point raised (at iteration)")
    ax.axvline(1.0, color="k", ls="--", label="ρ = 1 (prediction)")
    ax.set(xscale="log", xlabel="loop gain ρ = max spectral radius of H G at H F_EXT", ylabel="iteration",
           title="Fixed-point iteration (eq. 33) converges only where ρ < 1")
    ax.legend(fontsize=8)
    return fig


def ensemble_spectra(ds, name="scenario3", dof="heave"):
    """Mean and 5-95 % band of the amplitude spectra over the realisations, NFD and equivalent linearization."""
    s = ds.sel(scenario=name, dof=dof)
    om = s.omega.values
    fig, ax = plt.subplots(figsize=(7, 3.6), layout="constrained")
    for i, sim in enumerate(s.simulation.values):
        a = s.amplitude.sel(simulation=sim).values          # (realization, bin)
        if np.all(np.isnan(a)):
            continue
        lo, mid, hi = np.nanpercentile(a, [5, 50, 95], axis=0)
        keep = np.isfinite(om) & (om < 2.5)
        ax.plot(om[keep], np.nanmean(a, axis=0)[keep], color=f"C{i}", label=f"{sim}: mean")
        ax.fill_between(om[keep], lo[keep], hi[keep], color=f"C{i}", alpha=0.25, label=f"{sim}: 5-95 %")
    ax.set(xlabel="ω (rad/s)", ylabel=f"{dof} amplitude ({'m' if dof == 'heave' else 'rad'})",
           title=f"{name}: {ds.sizes['realization']} random-phase realisations")
    ax.legend(fontsize=8)
    return fig


def ensemble_discrepancy(ds):
    """Histogram of the equivalent-linearization discrepancy at heave resonance over the realisations,
    with this reconstruction's seed 1 and the report's single numbers (11 %, 35 %)."""
    fig, ax = plt.subplots(figsize=(8, 3.6), layout="constrained")
    for i, name in enumerate(ds.scenario.values):
        v = 100 * ds.discrepancy.sel(scenario=name).values
        if np.all(np.isnan(v)):
            continue
        ax.hist(v, bins=25, alpha=0.5, color=f"C{i}",
                label=f"{name}: mean {np.mean(v):.1f} %, sd {np.std(v):.1f} %")
        ax.axvline(100 * float(ds.seed1_discrepancy.sel(scenario=name)), color=f"C{i}", lw=1.5,
                   label=f"{name}: seed 1")
        rep = float(ds.report_discrepancy.sel(scenario=name))
        if np.isfinite(rep):
            ax.axvline(100 * rep, color=f"C{i}", lw=2, ls="--", label=f"{name}: the report ({100 * rep:g} %)")
    ax.set(xlabel="|A_EL − A_NFD| / A_NFD at heave resonance (%)", ylabel="realisations",
           title=f"One seed or {ds.sizes['realization']}")
    ax.legend(fontsize=7)
    return fig


def ensemble_significant(ds):
    """Significant single amplitudes (2 sqrt(m0)) of heave and pitch over the realisations, per scenario."""
    fig, axes = plt.subplots(1, 2, figsize=(8, 3.4), layout="constrained")
    for ax, dof, unit, f in zip(axes, ("heave", "pitch"), ("m", "deg"), (1.0, 180 / np.pi)):
        data, labels = [], []
        for name in ds.scenario.values:
            for sim in ds.simulation.values:
                v = f * ds.significant_amplitude.sel(scenario=name, simulation=sim, dof=dof).values
                if np.all(np.isnan(v)):
                    continue
                data.append(v)
                labels.append(f"{name[-1]} {'NFD' if sim == 'nfd' else 'EL'}")
        ax.boxplot(data, tick_labels=labels)
        ax.set(title=f"significant {dof} amplitude ({unit})", xlabel="scenario, program")
    return fig


def sweep_scaling(workers, seconds, n_solves):
    """Wall time of a Dask sweep against the number of local workers, with ideal scaling."""
    w, s = np.asarray(workers, float), np.asarray(seconds, float)
    fig, ax = plt.subplots(figsize=(5, 3.2), layout="constrained")
    ax.plot(w, s, "o-", label="measured")
    ax.plot(w, s[0] * w[0] / w, "k--", label="ideal")
    ax.set(xlabel="workers", ylabel="wall time (s)", xticks=w, title=f"Sweep of {n_solves} NFD solves")
    ax.legend()
    return fig
