"""Figures: every picture the tool draws, from numbers the commands have already computed.

Nothing here reads a run or computes a metric; each function takes arrays or rows and a
path, and writes the PNG through a temporary name (save), so a figure is never half-written.
"""
import os
import textwrap

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def save(fig, path):
    from .runs import OutputError
    fig.tight_layout()
    try:
        fig.savefig(path + ".part.png", dpi=120)
        os.replace(path + ".part.png", path)
    except OSError as e:
        if os.path.exists(path + ".part.png"):
            os.remove(path + ".part.png")
        raise OutputError(f"{path}: cannot write ({e.strerror})")
    finally:
        plt.close(fig)


def compare_sphysics(rows, threshold, threshold_fraction, box, reference_name, path):
    """Position differences against time; rows are compare_sphysics.csv's (time at 3/4, max 5,
    rms 6, max over all rows 7)."""
    t = [r[4] if np.isfinite(r[4]) else r[3] for r in rows]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.semilogy(t, [max(r[5], 1e-12) for r in rows], "o-", label="max |position difference|, active particles")
    ax.semilogy(t, [max(r[6], 1e-12) for r in rows], "s--", label="rms, active particles")
    if any(r[7] > r[5] for r in rows):
        ax.semilogy(t, [max(r[7], 1e-12) for r in rows], "x:", label="max, all fluid rows")
    ax.axhline(threshold, color="k", lw=0.8, ls=":", label=f"{threshold_fraction:g} of the {box:g} m box")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("fluid particle position difference (m)")
    ax.set_title(f"intusph-sph against the original SPHysics 2-D: {reference_name}")
    ax.legend(fontsize=8)
    save(fig, path)


def laplace(profiles, rows, title, path):
    """The time-averaged central-line profiles, the jump and the L2 norm against dx/R;
    profiles are (dx/R, x/R, p - ambient, theory), rows laplace.csv's."""
    fig, (a0, a1, a2) = plt.subplots(1, 3, figsize=(15, 4))
    for ratio, xr, pr, _ in profiles:
        a0.plot(xr, pr, ".-", ms=3, lw=0.8, label=f"SPH, dx/R = {ratio:g}")
    if profiles:
        xs = np.linspace(profiles[0][1].min(), profiles[0][1].max(), 400)
        a0.plot(xs, np.where(np.abs(xs) < 1, profiles[0][3], 0.0), "k--", label="Young-Laplace")
    a0.set_xlabel("x / R (central line)")
    a0.set_ylabel("pressure - ambient (Pa), time-averaged")
    a0.legend(fontsize=8)
    r = np.array([row[1] for row in rows])
    a1.plot(r, [row[2] for row in rows], "o", label="SPH")
    a1.axhline(rows[0][3], color="k", ls="--", label="Young-Laplace")
    a1.set_xlabel("dx / R")
    a1.set_ylabel("pressure jump (Pa)")
    a1.legend()
    a2.loglog(r, [row[5] for row in rows], "o-", label="L2 norm (6.2)")
    if len(r):
        ref = rows[0][5]
        a2.loglog(r, ref * (r / r[0]), "k:", label="first order")
        a2.loglog(r, ref * (r / r[0]) ** 2, "k--", label="second order")
    a2.set_xticks(r)
    a2.set_xticklabels([f"{v:g}" for v in r])
    a2.minorticks_off()
    a2.set_xlabel("dx / R")
    a2.set_ylabel("L2 norm of pressure, central line")
    a2.legend()
    fig.suptitle(title)
    save(fig, path)


def profile(s, values, t, reference, line, field, reference_label, title, path):
    """A field along a line; reference is None or a curve at s (rho0 g (H - s), an erfc)."""
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(s, values, ".", ms=4, label=f"SPH, t = {t:.3g} s")
    if reference is not None:
        ax.plot(s, reference, "k-", label=reference_label)
    ax.set_xlabel(f"{line} (m)")
    units = {"pressure": " (Pa)", "density": " (kg/m^3)", "speed": " (m/s)", "temperature": " (C)"}
    ax.set_ylabel(field + units.get(field, ""))
    ax.set_title(title)
    ax.legend()
    save(fig, path)


def front(times, fronts, data, data_label, title, path):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(times, fronts, "-", label="intusph-sph")
    ax.plot(data[:, 0], data[:, 1], "o", label=data_label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("front position (m)")
    ax.set_title(title)
    ax.legend()
    save(fig, path)


def film(t, gap_mm, count, title, path):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(t, gap_mm, "-o", ms=3, label="gap between the gas fronts (mm)")
    ax.plot(t, count, "-s", ms=3, label="melt particles in the film")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("gap (mm); particles")
    ax.set_title(title)
    ax.legend()
    save(fig, path)


def decay(t, ke_ratio, rate, theory, re, title, path):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.semilogy(t, ke_ratio, "-", label=f"intusph-sph (velocity rate {rate:.4f} 1/s)")
    ax.semilogy(t, np.exp(-2 * theory * t), "--", label=f"exp(-16 pi^2 t / Re), Re = {re:g}")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("kinetic energy / initial")
    ax.set_title(title)
    ax.legend()
    save(fig, path)


def slices(frames, field, axis_names, title, path):
    """One panel per frame: (t, x, y, values) for a field, or (t, x, y, groups) for phases,
    groups a list of (label, mask) with the walls first."""
    fig, axes = plt.subplots(1, len(frames), figsize=(3.6 * len(frames) + 1.2, 3.8), squeeze=False)
    palette = plt.get_cmap("tab10")
    units = {"pressure": "pressure (Pa)", "density": "density (kg/m^3)"}
    sc = None
    for ax, (t, x, y, values) in zip(axes[0], frames):
        if field == "phase":
            # One colour per named phase, walls grey: a categorical legend, not a colour bar.
            for k, (label, mask) in enumerate(values):
                colour = "0.6" if k == 0 else palette((k - 1) % 10)
                ax.scatter(x[mask], y[mask], color=colour, s=2, label=label)
        else:
            sc = ax.scatter(x, y, c=values, s=2, cmap="viridis")
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:.3g} s")
        ax.set_xlabel(f"{axis_names[0]} (m)")
        ax.set_ylabel(f"{axis_names[1]} (m)")
    if field == "phase":
        axes[0][-1].legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), markerscale=4, fontsize=8, frameon=False)
    else:
        fig.colorbar(sc, ax=axes[0].tolist(), label=units.get(field, field))
    fig.suptitle(title, y=1.03)
    fig.savefig(path + ".part.png", dpi=120, bbox_inches="tight")
    plt.close(fig)
    os.replace(path + ".part.png", path)


def orifice(a, rayleigh, title, path):
    """a: orifice.csv's rows as an array; rayleigh None or (t, R(t), label)."""
    t = a[:, 0]
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.plot(1e3 * t, 1e6 * a[:, 2], "o-", ms=3, label="gas volume above the plate")
    a1.set_xlabel("time (ms)")
    a1.set_ylabel("volume (cm^3)")
    a1.legend(loc="upper left")
    a2.plot(1e3 * t, 1e3 * a[:, 3], "o-", ms=3, label="height above the plate")
    a2.plot(1e3 * t, 1e3 * a[:, 6], "s--", ms=3, label="hemisphere-equivalent radius")
    a2.plot(1e3 * t, 1e3 * a[:, 5], "^:", ms=3, label="sphere-equivalent radius")
    if rayleigh is not None:
        fine, radius, label = rayleigh
        a2.plot(1e3 * fine, 1e3 * radius, "k-", lw=1, label=label)
    a2.set_xlabel("time (ms)")
    a2.set_ylabel("length (mm)")
    a2.legend(fontsize=8)
    fig.suptitle(title)
    save(fig, path)


def radius(t, r_interface, r_volume, analytic, title, path):
    """Radius and growth rate; analytic None or the intusph-analytic patel array (t, R, ., dR/dt)."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    a1.plot(t, 1e3 * r_interface, "o-", ms=3, label="SPH, interface particles")
    a1.plot(t, 1e3 * r_volume, "s--", ms=3, label="SPH, volume-equivalent")
    if analytic is not None:
        a1.plot(analytic[:, 0], 1e3 * analytic[:, 1], "k-", label="analytic (intusph-analytic patel)")
    a1.set_xlabel("time (s)")
    a1.set_ylabel("bubble radius (mm)")
    a1.legend()
    if len(t) > 1:
        a2.plot(t, 1e3 * np.gradient(r_volume, t), "s--", ms=3, label="SPH, volume-equivalent")
        if analytic is not None:
            a2.plot(analytic[:, 0], 1e3 * analytic[:, 3], "k-", label="analytic")
    a2.set_xlabel("time (s)")
    a2.set_ylabel("growth rate dR/dt (mm/s)")
    a2.legend()
    fig.suptitle(title)
    save(fig, path)


def time_step(t, dt, title, path):
    """The time-step history (Figure 6.21 analogue)."""
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    ax.semilogy(t, dt, "-")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("time step (s)")
    ax.set_title(title)
    save(fig, path)


def patel(radii, path):
    """Appendix B's bubbles: radii maps the gas model to its (t, R, ...) array."""
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for gas, data in radii.items():
        ax.plot(data[:, 0], 1e3 * data[:, 1], label=gas.replace("_", " "))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("bubble radius (mm)")
    ax.set_title("Appendix B (Patel single bubble): radius against time")
    ax.legend()
    save(fig, path)


def expansion_scatter(series, measured, title, path):
    """Predicted against measured expansion ratio on log axes with the identity line; series
    is a list of (label, marker, predicted)."""
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    for label, marker, predicted in series:
        ax.plot(measured, predicted, marker, label=label, alpha=0.8)
    top = max(max(np.max(p) for _, _, p in series), np.max(measured)) * 1.2
    bottom = min(min(np.min(p) for _, _, p in series), np.min(measured)) / 1.2
    ax.plot([bottom, top], [bottom, top], "k--", lw=0.8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("measured expansion ratio")
    ax.set_ylabel("predicted expansion ratio")
    if title:
        ax.set_title(title)
    ax.legend()
    save(fig, path)


def report_table(rows, path):
    """The report's table as one picture (matplotlib only, no browser): each case, its
    target, our number and pass or miss, misses in red beside the passes."""
    wrap = lambda text, width: "\n".join(textwrap.wrap(str(text), width)) or "-"
    cells = [[wrap(c, 34), wrap(f, 9), wrap(t, 40), wrap(o, 26), "pass" if ok else "MISS"] for c, f, t, o, ok, _ in rows]
    lines = [max(cell.count("\n") + 1 for cell in row) for row in cells]
    # Heights in inches: one text line 0.17 in, so the table fits its rows exactly.
    heights = [0.3] + [0.17 * n + 0.1 for n in lines]
    table_height = sum(heights)
    fig = plt.figure(figsize=(13, table_height + 0.5))
    ax = fig.add_axes([0.01, 0.0, 0.98, table_height / (table_height + 0.5)])
    ax.axis("off")
    table = ax.table(cellText=cells, colLabels=["case", "thesis figure", "target", "ours", "result"],
                     colWidths=[0.28, 0.08, 0.34, 0.22, 0.08], bbox=[0, 0, 1, 1], cellLoc="left")
    table.auto_set_font_size(False)
    table.set_fontsize(8)
    for (r, c), cell in table.get_celld().items():
        cell.set_height(heights[r] / table_height)
        cell.PAD = 0.02
        if r == 0:
            cell.set_text_props(weight="bold")
            cell.set_facecolor("#dddddd")
        elif c == 4:
            ok = rows[r - 1][4]
            cell.set_facecolor("#d8f0d8" if ok else "#f5d0d0")
            cell.get_text().set_color("#060" if ok else "#a00")
    passed = sum(1 for r in rows if r[4])
    fig.suptitle(f"intusph validation report: {passed} pass, {len(rows) - passed} miss", fontsize=12)
    fig.savefig(path + ".part.png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    os.replace(path + ".part.png", path)


def coating_expansion(t, E, analytic, bubble_t, bubble_r, title, path):
    """E(t) against the analytic cells; the bubble count and radius distribution over time."""
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(15, 4.2))
    a1.plot(t, E, "-", lw=2, label="SPH coating (intusph-sph)")
    styles = {"reciprocal": "k--", "printed": "k:"}
    for shell, (ta, Ea) in analytic.items():
        # every row within the run, and the first beyond its end (the curve reaches it)
        keep = (ta >= t[0]) & (ta <= t[-1])
        beyond = np.nonzero(ta > t[-1])[0]
        if beyond.size:
            keep[beyond[0]] = True
        a1.plot(ta[keep], Ea[keep], styles.get(shell, "k-"), label=f"analytic cells, {shell} shell factor")
    a1.set_xlabel("time (s)")
    a1.set_ylabel("expansion ratio E = thickness / DFT")
    a1.set_yscale("log")
    a1.legend(fontsize=8)
    a1.set_title("expansion")
    if len(bubble_t):
        times = np.unique(bubble_t)
        counts = [int((bubble_t == x).sum()) for x in times]
        a2.step(times, counts, where="post")
        quartiles = np.array([np.percentile(bubble_r[bubble_t == x], [10, 50, 90]) for x in times])
        a3.fill_between(times, 1e3 * quartiles[:, 0], 1e3 * quartiles[:, 2], alpha=0.3, label="10-90 %")
        a3.plot(times, 1e3 * quartiles[:, 1], "-", label="median")
        a3.legend(fontsize=8)
    a2.set_xlabel("time (s)")
    a2.set_ylabel("bubbles")
    a2.set_title("bubble count")
    a3.set_xlabel("time (s)")
    a3.set_ylabel("equivalent radius (mm)")
    a3.set_title("bubble sizes")
    fig.suptitle(textwrap.shorten(title, 140))
    save(fig, path)


def coating_snapshots(frames, spacing, title, path):
    """The layer at a few times (x-z): melt particles by a field, walls grey, voids empty."""
    fig, axes = plt.subplots(1, len(frames), figsize=(3.6 * len(frames), 4.2), sharey=True)
    axes = np.atleast_1d(axes)
    top = max(float(x[kind == 0, 2].max()) for _, x, kind, _, _ in frames) + 2 * spacing
    values = np.concatenate([v[kind == 0] for _, _, kind, v, _ in frames])
    vmin, vmax = float(values.min()), float(values.max())
    for ax, (time, x, kind, value, field) in zip(axes, frames):
        melt, wall = kind == 0, kind > 0
        size = 2.0
        ax.scatter(1e3 * x[wall, 0], 1e3 * x[wall, 2], s=size, c="0.6", marker="s", linewidths=0)
        sc = ax.scatter(1e3 * x[melt, 0], 1e3 * x[melt, 2], s=size, c=value[melt], vmin=vmin,
                        vmax=max(vmax, vmin + 1e-12), cmap="viridis", marker="s", linewidths=0)
        ax.set_aspect("equal")
        ax.set_ylim(1e3 * float(x[:, 2].min()), 1e3 * top)
        ax.set_title(f"t = {time:.4g} s")
        ax.set_xlabel("x (mm)")
    axes[0].set_ylabel("z (mm)")
    fig.suptitle(title)
    fig.tight_layout(rect=(0, 0, 0.92, 1))
    fig.colorbar(sc, cax=fig.add_axes((0.93, 0.2, 0.012, 0.6)), label=frames[0][4])
    fig.savefig(path, dpi=120)
    plt.close(fig)
