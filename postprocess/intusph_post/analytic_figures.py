"""Figures for the CSV files intusph-analytic writes, one function per subcommand.

A fire engineer hands these on, so each carries what it shows in its title (the specimen
or coating, the DFT, the section factor and the fire, read from the CSV's own comment
lines and command line), legends in words rather than column names, the limit
temperature with the time it is reached and its band, the measured expansion where the
specimen has one, and time ticks that stay readable on short runs.
"""
import os
import re
import textwrap

import numpy as np
from matplotlib.ticker import MaxNLocator

from .plots import expansion_scatter, plt, save
from .runs import column, group_by

# Column suffixes and what they mean on an axis or in a legend.
UNITS = {"C": "C", "K": "K", "s": "s", "min": "min", "m": "m", "mm": "mm", "Pa": "Pa",
         "W_per_mK": "W/(m K)", "per_m": "1/m", "Pa_s": "Pa s", "N_per_m": "N/m", "kg": "kg"}
QUANTITIES = {"C": "temperature", "K": "temperature", "m": "length", "mm": "length",
              "Pa": "pressure", "W_per_mK": "conductivity", "kg": "mass"}
WORDS = {"gas": "gas (fire curve)", "fire": "fire (gas)", "surface": "coating surface",
         "steel": "steel", "temperature": "temperature", "radius": "bubble radius",
         "pressure": "gas pressure", "shell": "shell radius"}


def split_unit(name):
    """'steel_C' -> ('steel', 'C'); 'lambda_W_per_mK' -> ('lambda', 'W_per_mK')."""
    for unit in sorted(UNITS, key=len, reverse=True):
        if name.endswith("_" + unit):
            return name[: -len(unit) - 1], unit
    return name, ""


def legend_name(name):
    base = split_unit(name)[0]
    return WORDS.get(base, base.replace("_", " "))


def axis_label(name):
    """'radius_m' -> 'bubble radius (m)'; a name without words of its own by its quantity."""
    base, unit = split_unit(name)
    quantity = WORDS.get(base) or QUANTITIES.get(unit, base.replace("_", " "))
    return f"{quantity} ({UNITS[unit]})" if unit else quantity


def wrapped(text, width):
    return textwrap.fill(text, width)


def time_axis(ax, seconds):
    """Minutes for runs longer than 10 min, else seconds; at most 8 readable ticks. Returns
    the times in the axis's unit, and the unit."""
    minutes = seconds.size and seconds[-1] - seconds[0] > 600
    unit = "min" if minutes else "s"
    ax.set_xlabel(f"time ({unit})")
    ax.xaxis.set_major_locator(MaxNLocator(nbins=8, steps=[1, 2, 2.5, 5, 10]))
    return (seconds / 60.0 if minutes else seconds), unit


def coating_name(info):
    """The coating's file when the command named one, else the shipped coating."""
    coating = info["options"].get("--coating")
    return os.path.splitext(os.path.basename(coating))[0] if isinstance(coating, str) else "shipped coating"


def single_curve(x, y, xlabel, ylabel, title, path, log_x=False):
    """One line of y against x, titled (the figures of one series)."""
    fig, ax = plt.subplots(figsize=(7, 4.6))
    (ax.semilogx if log_x else ax.plot)(x, y, "o-" if log_x else "-", lw=2)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(wrapped(title, 75), fontsize=10)
    save(fig, path)


def _number(text):
    return None if text in (None, "not reached") else float(text)


def limit_result(info):
    """(limit C, time min, band low min, band high min) from steel's first line; None where
    the steel does not reach the limit or the command gives no band."""
    first = info["first"]
    m = re.search(r"steel reaches ([-\d.e+]+) C at ([\d.]+) min(?: \(band ([\d.]+|not reached) to "
                  r"([\d.]+|not reached) min)?", first)
    if m:
        return float(m.group(1)), float(m.group(2)), _number(m.group(3)), _number(m.group(4))
    m = re.search(r"steel stays below ([-\d.e+]+) C", first)
    limit = float(m.group(1)) if m else float(info["options"].get("--limit", 550.0))
    return limit, None, None, None


def steel(rows, info, path):
    """Gas and steel temperature with the limit line and its time and band; beside it the
    expansion ratio and conductivity of the coating the steel saw (multi-/one-layer)."""
    header = list(rows[0].keys())
    coated = "expansion_ratio" in header
    fig, axes = plt.subplots(1, 2 if coated else 1, figsize=(12.5 if coated else 7, 4.6))
    axes = np.atleast_1d(axes)
    ax = axes[0]
    t, unit = time_axis(ax, column(rows, "time_s"))
    ax.plot(t, column(rows, "gas_C"), label="gas (fire curve)")
    ax.plot(t, column(rows, "steel_C"), lw=2, label="steel")
    limit, t_limit, low, high = limit_result(info)
    ax.axhline(limit, color="C3", ls="--", lw=1, label=f"limit {limit:g} C")
    if t_limit is not None:
        if low is not None or high is not None:
            # A band end the run does not reach is the run's end.
            start, stop = low if low is not None else t[0], high if high is not None else t[-1]
            ax.axvspan(start, stop, color="C3", alpha=0.12,
                       label=f"band {start:.1f}-{stop:.1f} min: the expansion model's error")
        ax.axvline(t_limit, color="C3", lw=1)
        ax.annotate(f"{limit:g} C at {t_limit:.1f} min", (t_limit, limit), xytext=(6, -16),
                    textcoords="offset points", color="C3")
    else:
        ax.annotate(f"{limit:g} C not reached in {t[-1]:.4g} {unit}",
                    (t[0], limit), xytext=(4, 6), textcoords="offset points", color="C3")
    ax.set_ylabel("temperature (C)")
    ax.legend(loc="lower right", fontsize=9)
    if coated:
        a2 = axes[1]
        t2 = time_axis(a2, column(rows, "time_s"))[0]
        a2.plot(t2, column(rows, "expansion_ratio"), color="C2", label="expansion ratio")
        a2.set_ylabel("expansion ratio (thickness / DFT)", color="C2")
        a3 = a2.twinx()
        a3.plot(t2, column(rows, "coating_conductivity_W_per_mK"), color="C4",
                label="coating conductivity")
        a3.set_ylabel("coating conductivity (W/(m K))", color="C4")
        a2.set_title("the coating the steel saw")
    m = re.match(r"model (.+?), section factor ([\d.e+-]+) 1/m, DFT ([\d.e+-]+) mm, fire ([^;]+);",
                 info["first"])
    if m:
        model, sf, dft, fire = m.groups()
        model = model.replace(", layer heating rate ", " model, layer heating rate ", 1)
        model = model if " model" in model else model + " model"
        coating = "EN 1993-1-2" if model.startswith("en1993") else coating_name(info)
        fig.suptitle(textwrap.fill(f"Protected steel, {coating}: DFT {dft} mm, section factor {sf} 1/m, "
                                   f"fire {fire} ({model})", 110 if coated else 70), fontsize=11)
    note = ("Not compared with measured steel records." if "not been compared with measured" in info["first"]
            else "")
    if low is not None or high is not None:
        note += " Band: the run with the expansion ratios scaled by 1 -/+ the expansion model's error against measured."
    if note:
        fig.text(0.01, 0.005, note.strip(), fontsize=8, color="0.35")
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    save(fig, path)


def expansion(rows, info, path):
    """Figures 3.10-3.26: E(t) with the measured E where the specimen has one, and the
    temperatures that drove it."""
    fig, axes = plt.subplots(1, 2, figsize=(12.5, 4.6))
    t = time_axis(axes[0], column(rows, "time_s"))[0]
    axes[0].plot(t, column(rows, "expansion_ratio"), lw=2, label="predicted (Chapter 3 model)")
    m = re.search(r"measured E ([\d.e+-]+)", info["first"])
    if m:
        measured = float(m.group(1))
        axes[0].axhline(measured, color="k", ls="--", lw=1, label=f"measured final E {measured:g}")
    axes[0].set_ylabel("expansion ratio (thickness / DFT)")
    axes[0].legend(loc="lower right", fontsize=9)
    time_axis(axes[1], column(rows, "time_s"))
    for name in ("fire_C", "surface_C", "steel_C"):
        values = column(rows, name)
        if np.ptp(values) > 0:  # the cone's ambient is a constant: no line for it
            axes[1].plot(t, values, label=legend_name(name))
    axes[1].set_ylabel("temperature (C)")
    axes[1].legend(fontsize=9)
    first = info["first"]
    fig.suptitle(wrapped("Coating expansion, " + coating_name(info) + ": " + first, 120), fontsize=11)
    validation = next((line for line in info["lines"] if line.startswith("validation:")), "")
    if validation:
        fig.text(0.01, 0.005, validation, fontsize=8, color="0.35")
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    save(fig, path)


def uniform_expansion(rows, info, path):
    """expansion --heating-rate: E against temperature (Figure 4.1's curve for one rate)."""
    single_curve(column(rows, "temperature_C"), column(rows, "expansion_ratio"), "temperature (C)",
                 "expansion ratio (thickness / DFT)",
                 f"Coating expansion, {coating_name(info)}: {info['first']}", path)


def calibrate(rows, info, path):
    """Predicted against measured, the calibrated model's training specimens told apart from
    its validation ones."""
    fig, ax = plt.subplots(figsize=(7, 5.6))
    measured = column(rows, "measured_E")
    train = np.array([r["role"] == "train" for r in rows])
    ax.plot(measured, column(rows, "thesis_E"), "s", color="0.6", alpha=0.7, label="thesis")
    ax.plot(measured, column(rows, "default_E"), "x", color="C1", label="ours, default")
    calibrated = column(rows, "calibrated_E")
    ax.plot(measured[~train], calibrated[~train], "o", mfc="none", color="C0",
            label=f"ours, calibrated: validation ({int((~train).sum())})")
    ax.plot(measured[train], calibrated[train], "o", color="C3",
            label=f"ours, calibrated: training ({int(train.sum())})")
    values = np.concatenate([measured, calibrated, column(rows, "default_E"), column(rows, "thesis_E")])
    lo, hi = values.min() / 1.2, values.max() * 1.2
    ax.plot([lo, hi], [lo, hi], "k--", lw=0.8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("measured expansion ratio")
    ax.set_ylabel("predicted expansion ratio")
    m = re.match(r"(\S+) = ([\d.e+-]+) fitted on (\d+) training specimens \(MAPE ([\d.e+-]+) %\); "
                 r"validation on the other (\d+) \(MAPE ([\d.e+-]+) %\)", info["first"])
    if m:
        name, value, n_train, train_mape, n_validate, validate_mape = m.groups()
        ax.set_title(f"Calibration of {name} = {float(value):.4g} ({coating_name(info)})\n"
                     f"training MAPE {float(train_mape):.1f} %, validation MAPE {float(validate_mape):.1f} %",
                     fontsize=10)
    ax.legend(fontsize=9)
    save(fig, path)


def screen(rows, info, path):
    """The formulations ranked by the time to the limit, each with its band."""
    fig, ax = plt.subplots(figsize=(8, 1.8 + 0.5 * len(rows)))
    # Ranked from the top; numbered, since two formulations may share a name.
    names = [f"{r['rank']}. {r['name']}" for r in rows][::-1]
    times = np.array([float(r["time_to_limit_min"]) for r in rows][::-1])
    low = np.array([float(r["band_low_min"]) for r in rows][::-1])
    high = np.array([float(r["band_high_min"]) for r in rows][::-1])
    shown = np.where(times >= 0, times, np.nan)
    y = np.arange(len(names))
    ax.barh(y, shown, color="C0", alpha=0.8, label="time to the limit")
    ax.set_yticks(y, names)
    reached = (times >= 0) & (low >= 0) & (high >= 0)
    ax.errorbar(times[reached], y[reached], xerr=[times[reached] - low[reached], high[reached] - times[reached]],
                fmt="none", ecolor="k", capsize=4, label="band: the expansion model's error")
    for k, r in enumerate(rows[::-1]):
        if r.get("overlaps_next") == "yes":
            ax.annotate("overlaps the next", (high[k] if high[k] >= 0 else 0, k), xytext=(4, 0),
                        textcoords="offset points", va="center", fontsize=8, color="C3")
    ax.set_xlabel("time for the steel to reach the limit (min)")
    m = re.match(r"fire (\S+), Ap/V ([\d.e+-]+) 1/m, DFT ([\d.e+-]+) mm, limit ([\d.e+-]+) C",
                 info["first"])
    if m:
        fire, sf, dft, limit = m.groups()
        ax.set_title(f"Formulations ranked: fire {fire}, section factor {sf} 1/m, DFT {dft} mm, "
                     f"limit {limit} C", fontsize=10)
    ax.set_xlim(0, max(1.0, float(np.nanmax(np.concatenate([shown, high[high >= 0], [0]])))) * 1.25)
    ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.35 if len(rows) < 4 else -0.15), ncol=2)
    save(fig, path)


def conductivity(rows, info, path):
    """Figures 4.1-4.3: expansion and char conductivity under uniform heating, per rate."""
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.6))
    for rate, group in group_by(rows, "rate_C_per_min").items():
        T = column(group, "temperature_C")
        for ax, name in zip(axes, ("expansion_ratio", "apparent_W_per_mK", "effective_W_per_mK")):
            ax.plot(T, column(group, name), label=f"{float(rate):g} C/min")
    for ax, label in zip(axes, ("expansion ratio (Fig. 4.1)", "apparent conductivity (W/(m K)) (Fig. 4.2)",
                                "effective conductivity (W/(m K)) (Fig. 4.3)")):
        ax.set_xlabel("temperature (C)")
        ax.set_ylabel(label)
    axes[2].set_yscale("log")
    axes[0].legend(title="heating rate", fontsize=9)
    fig.suptitle(f"Uniform heating, {coating_name(info)}: expansion and char conductivity")
    save(fig, path)


def parametric(rows, info, path):
    """Figures 4.14-4.27 in one scatter: the steel at 60 min by the multi-layer model against
    the ISO 834-extracted conductivity, per fire."""
    fig, ax = plt.subplots(figsize=(7, 5.6))
    for fire, group in group_by(rows, "fire").items():
        ax.plot(column(group, "steel60_multilayer_C"), column(group, "steel60_iso_lambda_C"), "o", label=fire)
    top = max(column(rows, "steel60_multilayer_C").max(), column(rows, "steel60_iso_lambda_C").max()) * 1.1
    ax.plot([0, top], [0, top], "k--", lw=0.8)
    ax.set_xlabel("steel at 60 min, multi-layer model (C)")
    ax.set_ylabel("steel at 60 min, ISO 834 conductivity (C)")
    sfs = sorted({r["section_factor_per_m"] for r in rows}, key=float)
    dfts = sorted({r["dft_mm"] for r in rows}, key=float)
    ax.set_title(wrapped(f"Chapter 4 study, {coating_name(info)}: section factors {', '.join(sfs)} 1/m, "
                         f"DFT {', '.join(dfts)} mm", 70) + "\nbelow the line: the ISO conductivity is unsafe",
                 fontsize=10)
    ax.legend(title="fire", fontsize=9)
    save(fig, path)


def insensitivity(rows, info, path):
    """Figure 3.8: final thickness against the number of nucleation sites."""
    single_curve(column(rows, "bubbles"), column(rows, "final_thickness_mm"),
                 "number of bubbles (nucleation sites)", "final thickness (mm)",
                 f"Insensitivity to the nucleation sites (Fig. 3.8): {info['first']}", path, log_x=True)


def tables(rows, info, path):
    """Tables 3.1-3.5 side by side: predicted against measured expansion ratio."""
    series = [("thesis", "s", column(rows, "thesis_E"))]
    if "zhang_E" in rows[0]:
        series.append(("Zhang et al.", "^", column(rows, "zhang_E")))
    series.append(("ours", "o", column(rows, "ours_E")))
    expansion_scatter(series, column(rows, "measured_E"),
                      wrapped(f"Tables 3.1-3.5, {coating_name(info)}: predicted against measured final "
                              "expansion", 60), path)


def curves(rows, info, columns, path):
    """Any other CSV (fire, patel, cell, inverse, reconstruct): the first column along x and
    the named columns (default: the first one or two) as lines with words for legends."""
    header = list(rows[0].keys())
    data = np.array([[float(r[h]) for h in header] for r in rows])
    fig, ax = plt.subplots(figsize=(7, 4.6))
    if header[0] == "time_s":
        x = time_axis(ax, data[:, 0])[0]
    else:
        x = data[:, 0]
        ax.set_xlabel(axis_label(header[0]))
    names = columns or header[1:3 if header[1] == "gas_C" else 2]
    for name in names:
        if name not in header:
            raise KeyError(name)
        ax.plot(x, data[:, header.index(name)], label=legend_name(name))
    ax.set_ylabel(axis_label(names[0]))
    if len(names) > 1:
        ax.legend(fontsize=9)
    title = f"intusph-analytic {info['kind']}" + (f": {info['first']}" if info["first"] else "")
    ax.set_title(wrapped(title, 80), fontsize=10)
    save(fig, path)


def inverse(rows, info, path):
    """EN 13381-4 (4.19): the effective conductivity against the mean temperature."""
    single_curve(column(rows, "mean_C"), column(rows, "lambda_W_per_mK"),
                 "mean of gas and steel temperature (C)", "effective conductivity (W/(m K))",
                 f"Effective conductivity by {info['first']}", path)


def figure(info, rows, columns, path):
    """The figure for one intusph-analytic CSV, by the subcommand that wrote it (info, from
    runs.analytic_header). Raises KeyError for a column the CSV lacks."""
    kind, header = info["kind"], list(rows[0].keys())
    if columns:
        return curves(rows, info, columns, path)
    if kind == "steel":
        return steel(rows, info, path)
    if kind == "expansion" and header[0] == "time_s":
        return expansion(rows, info, path)
    if kind == "expansion" and header[0] == "temperature_C":
        return uniform_expansion(rows, info, path)
    table = {"calibrate": calibrate, "screen": screen, "conductivity": conductivity,
             "parametric": parametric, "insensitivity": insensitivity, "tables": tables,
             "inverse": inverse}
    if kind in table:
        return table[kind](rows, info, path)
    return curves(rows, info, None, path)
