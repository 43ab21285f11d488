"""intusph-post report: the coarse validation suite, its table (passes and misses) and images."""
import csv
import datetime
import json
import os
import platform

import numpy as np

from . import plots
from .api import Table
from .runs import read_vtu, snapshots, write_text
from .runs import PostError, analytic_array, analytic_rows, column
from .metrics import (chapter3_scores, chapter3_tables, deformation_decay_rate, dft_trends, drop_deformation,
                      hydrostatic_layer_error)
from .commands import compare_sphysics, decay, front, laplace, orifice, profile, radius, slice_images


def _tool_status(bindir, name, *args):
    """Runs a tool that may fail the way a run can (a breakdown): its exit status and output."""
    import subprocess
    result = subprocess.run([os.path.join(bindir, name)] + list(args), capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


def _tool(bindir, name, *args):
    """Runs a tool that must succeed: its output, or PostError with what it said."""
    status, output = _tool_status(bindir, name, *args)
    if status != 0:
        raise PostError(f"{name} {' '.join(args)} failed: {output.strip()}")
    return output


def _variant_run(bindir, cases, runs, case_name, run_name, overrides, *solver_args):
    """Generates cases/CASE with `intusph-gen --set KEY=VALUE` overrides into runs/RUN (the
    schema checks every one: a key that no longer exists stops the report) and runs the solver."""
    run = os.path.join(runs, run_name)
    sets = [a for key_value in overrides for a in ("--set", key_value)]
    _tool(bindir, "intusph-gen", os.path.join(cases, case_name, "case.yaml"), *sets, "-o", run)
    _tool(bindir, "intusph-sph", run, "--quiet", *solver_args)
    return run


def _expansion_at(run, bindir, out, time=None):
    """E of a bubble-gas run and of the printed and reciprocal cells on its inputs (intusph-post
    expansion), at `time` (default: the run's end)."""
    from .commands import expansion
    post = os.path.join(out, "coating", os.path.basename(run))
    expansion(run, bin_dir=bindir, output=post)
    with open(os.path.join(post, "expansion.csv")) as f:
        rows = list(csv.DictReader(f))
    if time is not None:
        rows = [r for r in rows if float(r["time_s"]) <= time + 1e-9] or rows[:1]
    return rows, post


def coating_rows(bindir, cases, runs, out, quick, solver):
    rows = []
    # 6a: the closed 3-atm bubble of cases/bubble_cell_2d at dx = R0 / 5.
    end = "0.05" if quick else "0.1"
    run = _variant_run(bindir, cases, runs, "bubble_cell_2d", "coating_cell",
                       ["spacing=4e-5", f"time.end={end}"], "--no-vtu", *solver)
    bubbles = Table(os.path.join(run, "bubbles.csv"))
    cell = os.path.join(out, "coating_cell_2d.csv")
    _tool(bindir, "intusph-analytic", "cell", "--dimension", "2", "--R0", "2e-4", "--S0", "5e-4", "--Pg0", "3",
          "--eta", "1000", "--sigma", "0", "--shell-factor", "reciprocal", "--end", end, "--every", "0.0005", "-o", cell)
    ref = analytic_array(cell)
    t, R = bubbles["time"], bubbles["equivalent_radius"]
    worst = float(np.abs(R[1:] / np.interp(t[1:], ref[:, 0], ref[:, 1]) - 1).max())
    rows.append(("Coating: one 2-D cell, closed bubble at 3 atm in 1000 Pa s, dx = R0 / 5", "2.9-2.11 (2-D)",
                 "R(t) within 10 % of the 2-D Amon & Denson cylinder (intusph-analytic cell --dimension 2)",
                 f"{100 * worst:.1f} %", worst < 0.10, "-"))
    if quick:
        return rows
    # 6b and full expansion, from one run: the shipped layer heated on towards 600 C (2,700 s
    # at 10 C/min from 150 C), until it breaks down (breakdown_checks.speed: the melt torn) or
    # reaches the report's cap of 20,000 steps (the layer takes about 10,400 to 260 C).
    run = os.path.join(runs, "coating_layer_600C")
    _tool(bindir, "intusph-gen", os.path.join(cases, "coating_expansion_2d", "case.yaml"), "--set", "time.end=2700",
          "-o", run)
    status, _ = _tool_status(bindir, "intusph-sph", run, "--quiet", "--steps", "20000", *solver)
    diag = Table(os.path.join(run, "diagnostics.csv"))
    reached, T_reached = float(diag["time"][-1]), float(diag["T_max"][-1])
    series, post = _expansion_at(run, bindir, out)
    worst = max(abs(float(r["expansion_ratio"]) / float(r["analytic_printed"]) - 1) for r in series)
    last = min(series, key=lambda r: abs(float(r["temperature_C"]) - 235.0))  # for 6d
    rows.append(("Coating: the layer at 10 C/min from 150 C (cases/coating_expansion_2d, heated on)", "3.8, 4.1",
                 "E(t) within 25 % of the analytic cells on the same inputs (printed, the default)",
                 f"{100 * worst:.1f} % at worst to {T_reached:.0f} C (E {float(series[-1]['expansion_ratio']):.2f} "
                 f"against {float(series[-1]['analytic_printed']):.2f} printed, "
                 f"{float(series[-1]['analytic_reciprocal']):.2f} reciprocal)", worst < 0.25,
                 os.path.relpath(os.path.join(post, "expansion.png"), out)))
    how = {0: "stopped by the report's 20,000-step cap", 3: "broke down"}.get(status, f"exit {status}")
    ok = status == 0 and T_reached >= 600.0
    rows.append(("Coating: the layer at 10 C/min heated to full expansion (600 C)", "3.8, 4.1",
                 "reaches 600 C, E beside the analytic model's",
                 f"reached 600 C, E {float(diag['expansion_ratio'][-1]):.2f}" if ok else
                 f"{how} at {T_reached:.1f} C (t = {reached:.1f} s, E {float(diag['expansion_ratio'][-1]):.2f}), "
                 f"the step fallen to {float(diag['dt'][-1]):.1e} s ({diag['dt_limit'][-1]} limit)", ok, "-"))
    # 6d: 100 C/min against 10 C/min, at the same temperature (235 C).
    fast = _variant_run(bindir, cases, runs, "coating_expansion_2d", "coating_layer_fast",
                        ["thermal.walls.rate=100", "thermal.quasi_steady.top.rate=100", "time.end=51",
                         "time.output_interval=3"], *solver)
    fast_last = _expansion_at(fast, bindir, out)[0][-1]
    sph = float(fast_last["expansion_ratio"]) / float(last["expansion_ratio"])
    cells = float(fast_last["analytic_printed"]) / float(last["analytic_printed"])
    rows.append(("Coating: 100 against 10 C/min, E at 235 C", "4.1",
                 "the SPH ratio on the same side of 1 as the analytic cells'",
                 f"SPH {sph:.3f}, cells (printed) {cells:.3f}", (sph - 1) * (cells - 1) > 0, "-"))
    # 6c: two and four times the nucleation density (nuclei of 2 spacings, so that four times
    # the density still fits), E at 235 C within 10 % of each other.
    ratios, failed = [], []
    for factor in (1, 2, 4):
        try:
            dense = _variant_run(bindir, cases, runs, "coating_expansion_2d", f"coating_layer_N{factor}",
                                 [f"coating.nucleation.density={factor}e7", "coating.nucleation.radius=5e-5",
                                  "time.end=510"],
                                 *solver)
            ratios.append(float(_expansion_at(dense, bindir, out)[0][-1]["expansion_ratio"]))
        except PostError as e:  # a run that breaks down is a miss, shown with its reason
            failed.append(f"{factor}x: {str(e).splitlines()[-1][-160:]}")
    spread = max(ratios) / min(ratios) - 1 if len(ratios) == 3 else float("nan")
    measured = " / ".join(f"{e:.3f}" for e in ratios) + (f" ({100 * spread:.1f} %)" if not failed else "")
    rows.append(("Coating: 1x, 2x, 4x the nucleation density, E at 235 C", "3.8-3.9",
                 "within 10 % of each other", measured + ("; broke down: " + "; ".join(failed) if failed else ""),
                 not failed and spread < 0.10, "-"))
    rows.append(_specimen_row(bindir, cases, runs, out, solver, "A04SLOW"))
    # The gas resolved by particles against the bubble-pressure model, at 10 ms.
    resolved = _variant_run(bindir, cases, runs, "bubble_cell_resolved_2d", "coating_cell_resolved", [], "--no-vtu",
                            *solver)
    tracked = Table(os.path.join(resolved, "bubble.csv"))
    model_run = _variant_run(bindir, cases, runs, "bubble_cell_2d", "coating_cell_model", ["time.end=0.01"],
                             "--no-vtu", *solver)  # the same spacing as the resolved cell
    model = Table(os.path.join(model_run, "bubbles.csv"))
    r_resolved = float(np.interp(0.01, tracked["time"], tracked["radius_volume"]))
    r_model = float(np.interp(0.01, model["time"], model["equivalent_radius"]))
    gap = r_resolved / r_model - 1
    rows.append(("Coating: the cell with its gas resolved by particles (cases/bubble_cell_resolved_2d), 10 ms", "-",
                 "volume radius within 5 % of the bubble-pressure model's",
                 f"{1e3 * r_resolved:.3f} mm against {1e3 * r_model:.3f} mm ({100 * gap:+.1f} %)", abs(gap) < 0.05, "-"))
    return rows


def _specimen_row(bindir, cases, runs, out, solver, specimen):
    """6e: a specimen of Tables 3.1-3.5 with the default data. The shipped layer, given the
    specimen's DFT, has its bottom at the analytic model's steel and its top at the model's
    coating surface (both from `intusph-analytic expansion --specimen`, on the specimen's furnace
    curve and EN 1993 steel), from 20 C to the specimen's end, capped at 4,000 steps. Its E is
    printed beside the measured, the thesis's and the analytic model's."""
    folder = os.path.join(runs, f"coating_{specimen}")
    os.makedirs(folder, exist_ok=True)
    history = os.path.join(folder, "analytic.csv")
    _tool(bindir, "intusph-analytic", "expansion", "--specimen", specimen, "-o", history)
    model = analytic_rows(history)
    t_model, E_model = column(model, "time_s"), column(model, "expansion_ratio")
    curves = {}
    for name, source in (("steel", "steel_C"), ("surface", "surface_C")):
        curves[name] = os.path.join(folder, f"{name}.csv")
        write_text(curves[name], "time_s,temperature_C\n" +
                   "".join(f"{r['time_s']},{r[source]}\n" for r in model))
    tables = os.path.join(out, "tables.csv")  # the report's Chapter 3 rows wrote it (section 8)
    if not os.path.exists(tables):
        _tool(bindir, "intusph-analytic", "tables", "-o", tables)
    entry = next(r for r in analytic_rows(tables) if r["id"] == specimen)
    run = os.path.join(folder, "run")
    _tool(bindir, "intusph-gen", os.path.join(cases, "coating_expansion_2d", "case.yaml"),
          "--set", f"coating.dft={float(entry['dft_mm']) * 1e-3:.9g}", "--set", "thermal.initial_temperature=20",
          "--set", f"thermal.walls={{type: fire, curve: {curves['steel']}}}",
          "--set", f"thermal.quasi_steady.top={{type: fire, curve: {curves['surface']}}}",
          "--set", f"time.end={t_model[-1]:.9g}", "-o", run)
    status, _ = _tool_status(bindir, "intusph-sph", run, "--quiet", "--no-vtu", "--steps", "4000", *solver)
    diag = Table(os.path.join(run, "diagnostics.csv"))
    reached, E = float(diag["time"][-1]), float(diag["expansion_ratio"][-1])
    measured = float(entry["measured_E"])
    how = {0: "stopped by the report's 4,000-step cap", 3: "broke down"}.get(status, f"exit {status}")
    ok = status == 0 and reached >= t_model[-1] - 1e-6 and abs(E / measured - 1) < 0.25
    return (f"Coating: specimen {specimen} ({entry['heating']} furnace, DFT {entry['dft_mm']} mm, model steel), "
            "the layer's final E", "Table 3.1",
            "reaches the specimen's end, E within 25 % of measured",
            f"SPH E {E:.2f} at {reached:.0f} s ({how}; the layer at {float(diag['T_min'][-1]):.0f}-{float(diag['T_max'][-1]):.0f} C), the analytic "
            f"model's {float(np.interp(reached, t_model, E_model)):.2f} there; final E: measured {measured:.1f}, "
            f"analytic {float(entry['ours_E']):.2f}, thesis {float(entry['thesis_E']):.1f}", ok, "-")


class _Rows(list):
    """The report's rows, each printed as it is measured: a report runs for minutes."""

    def append(self, row):
        super().append(row)
        print(f"  [{len(self):2d}] {'pass' if row[4] else 'MISS'}  {row[0]}: {row[3]}", flush=True)

    def __iadd__(self, more):
        for row in more:
            self.append(row)
        return self


def _provenance(bindir, runs, quick, precision):
    """What the report ran on: the toolkit's version and commit (from a run's summary.json),
    the date, the machine, its cores, the threads and whether it was --quick."""
    version, commit = "unknown", "unknown"
    for name in sorted(os.listdir(runs)) if os.path.isdir(runs) else []:
        path = os.path.join(runs, name, "summary.json")
        if os.path.exists(path):
            with open(path) as f:
                summary = json.load(f)
            version, commit = summary.get("version", version), summary.get("commit", commit)
            break
    threads = os.environ.get("OMP_NUM_THREADS") or f"all ({os.cpu_count()})"
    return (f"intusph {version} (commit {commit}); {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC; "
            f"machine {platform.node()} ({platform.machine()}, {os.cpu_count()} cores); threads {threads}; "
            f"{'quick' if quick else 'full'} report; solver precision {precision}")


def report(bin_dir, cases, reference, quick=False, precision="double", output=None):
    """Runs the coarse validation suite with the executables in bin_dir, the shipped cases and
    the reference data, and writes report.md, index.html and their images into output
    (default ./report). Returns the rows: (case, thesis figure, target, measured, pass, image)."""
    bindir = bin_dir
    # Every solver run of the report in the chosen precision (report --precision).
    solver = ("--precision", precision)
    out = output or "report"
    runs = os.path.join(out, "runs")
    os.makedirs(runs, exist_ok=True)
    rows = _Rows()  # (case, thesis figure, target, measured, pass, image)
    print(f"report: running the {'quick' if quick else 'full'} validation suite into {out}", flush=True)

    # 1. Side by side with the original SPHysics 2-D.
    ref = os.path.join(reference, "sphysics2d", "case1_dambreak")
    if os.path.isdir(ref):
        run = os.path.join(runs, "sphysics_case1")
        _tool(bindir, "intusph-gen", "--from-sphysics", os.path.join(ref, "Case1.txt"), "-o", run, "--format", "sphysics")
        _tool(bindir, "intusph-sph", run, "--sphysics-output", "--no-vtu", "--quiet", *solver)
        compare_sphysics(run, ref, threshold=1e-4, output=out)
        with open(os.path.join(out, "compare_sphysics.csv")) as f:
            last = list(csv.DictReader(f))[-1]
        worst = float(last["max_dx_m"])
        rows.append(("SPHysics Case 1, original vs intusph (t = 0.1 s)", "-", "largest position difference < 1e-4 of the 4 m box (4e-4 m)",
                     f"{worst:.2e} m", worst < 4e-4, "compare_sphysics.png"))

    # 2. Hydrostatic tank, 2-D (coarse).
    run = _variant_run(bindir, cases, runs, "hydrostatic_tank_2d", "hydrostatic_2d",
                       ["spacing=0.02"] + (["time.end=1.0"] if quick else []), *solver)
    end = 1.0 if quick else 2.0
    err = hydrostatic_layer_error(run, end - 0.5)
    profile(run, "0.25", line="z", field="pressure", hydrostatic="case", output=out)
    rows.append(("Hydrostatic tank 2-D, dx = 0.02 m", "-", "within 2 % of rho0 g (H - z)", f"{100 * err:.2f} %", err < 0.02,
                 "profile_pressure_z.png"))

    # 3. Static drop, 2-D water-water, dx/R = 0.25.
    run = os.path.join(runs, "static_drop_2d")
    _tool(bindir, "intusph-gen", os.path.join(cases, "static_drop_water_water_2d_dxR025", "case.yaml"), "-o", run)
    _tool(bindir, "intusph-sph", run, "--quiet", *solver)
    laplace([run], fraction=0.5, output=out)
    with open(os.path.join(out, "laplace.csv")) as f:
        row = list(csv.DictReader(f))[0]
    rel = float(row["relative_error"])
    rows.append(("Static drop water-water 2-D, dx/R = 0.25 (Table 6.1)", "6.5", "jump sigma/R = 25 Pa within 12.5 %",
                 f"{float(row['jump_Pa']):.2f} Pa ({100 * rel:+.1f} %)", abs(rel) < 0.125, "laplace.png"))
    slice_images(run, plane="y=0", field="phase", output=out)

    # 3b. The 3-D static drop's L2 norm against resolution (skipped in quick mode: about 4 min).
    if not quick:
        drops = []
        for tag in ("025", "020"):
            drop = os.path.join(runs, f"static_drop_3d_dxR{tag}")
            _tool(bindir, "intusph-gen", os.path.join(cases, f"static_drop_water_water_3d_dxR{tag}", "case.yaml"),
                  "-o", drop)
            _tool(bindir, "intusph-sph", drop, "--quiet", *solver)
            drops.append(drop)
        result = laplace(drops, fraction=0.5, output=os.path.join(out, "drop_3d"))
        l2 = " / ".join(f"{float(r['L2_norm']):.2f}" for r in result["rows"])
        rows.append(("Static drop water-water 3-D, the L2 norm's order, dx/R = 0.25 and 0.2 (Table 6.1)", "6.9",
                     "order of the L2 norm (6.2) in dx/R between 1 and 2",
                     f"{result['order']:.2f} (L2 {l2}; with dx/R = 0.1, a 34-minute run not in the report, 0.1)",
                     1 <= result["order"] <= 2, "drop_3d/laplace.png"))

    # 4. Appendix B, single bubble.
    radii = {}
    for gas in ("closed", "constant_pressure"):
        csv_path = os.path.join(out, f"patel_{gas}.csv")
        _tool(bindir, "intusph-analytic", "patel", "--gas", gas, "-o", csv_path)
        data = analytic_array(csv_path)
        radii[gas] = data
    plots.patel(radii, os.path.join(out, "patel.png"))
    for gas, target in (("closed", 10.67), ("constant_pressure", 11.17)):
        r = 1e3 * radii[gas][-1, 1]
        rows.append((f"Appendix B, {gas.replace('_', ' ')} bubble at 0.05 s", "B.1", f"{target} mm within 0.1 %",
                     f"{r:.4f} mm", abs(r - target) / target < 1e-3, "patel.png"))

    # 5. Dam-break front (skipped in quick mode: a 0.7 s run).
    data = os.path.join(reference, "experimental", "dambreak_front_koshizuka_oka_1996.csv")
    if not quick and os.path.exists(data):
        run = os.path.join(runs, "dambreak")
        _tool(bindir, "intusph-gen", "--from-sphysics", os.path.join(cases, "dambreak_2d", "Case1.txt"), "-o", run)
        _tool(bindir, "intusph-sph", run, "--end", "0.7", "--quiet", *solver)
        front(run, data, output=out)
        with open(os.path.join(out, "front.csv")) as f:
            worst = max(abs(float(r["front_m"]) - float(r["experiment_m"])) for r in csv.DictReader(f) if float(r["time_s"]) <= 0.7)
        rows.append(("Dam-break front vs Koshizuka & Oka (1996)", "-", "within 0.15 m (spread of SPH results)",
                     f"{worst:.3f} m", worst < 0.15, "front.png"))

    # 6. Taylor-Green vortex, Re = 100 (0.5 s in quick mode).
    run = _variant_run(bindir, cases, runs, "taylor_green_2d", "taylor_green_2d",
                       ["time.end=0.5"] if quick else [], "--no-vtu", *solver)
    rate, theory = decay(run, re=100.0, output=out)
    rows.append(("Taylor-Green vortex 2-D, Re = 100, dx = 0.02", "-", f"velocity decay {theory:.4f} 1/s within 5 %",
                 f"{rate:.4f} 1/s ({100 * (rate / theory - 1):+.1f} %)", abs(rate / theory - 1) < 0.05, "decay.png"))

    # 6b. A viscous drop relaxing under surface tension in the creeping limit (skipped in quick
    # mode: about a minute): the n = 2 mode's decay rate against sigma / (2 R mu).
    if not quick:
        run = _variant_run(bindir, cases, runs, "viscous_drop_relaxation_2d", "viscous_drop", ["time.end=300"], *solver)
        snaps = [(t, path) for t, path in snapshots(run) if t <= 300 + 1e-9]
        rate = deformation_decay_rate([t for t, _ in snaps], [drop_deformation(read_vtu(path)) for _, path in snaps])
        theory = 0.025 / (2 * 1e-3 * 1e4)  # the case's sigma, R and mu (cases/viscous_drop_relaxation_2d)
        rows.append(("Viscous drop relaxation 2-D, 1e4 Pa s, n = 2 mode (creeping limit)", "-",
                     f"decay rate sigma / (2 R mu) = {theory:.4g} 1/s within 10 %",
                     f"{rate:.4g} 1/s ({rate / theory:.2f} of it)", abs(rate / theory - 1) < 0.10, "-"))

    # 7. Bubble growth by gas insertion, 2-D, dx/R = 0.2 (Figures 6.19-6.21 analogues).
    run = os.path.join(runs, "bubble_growth_2d")
    _tool(bindir, "intusph-gen", os.path.join(cases, "bubble_growth_2d_dxR020", "case.yaml"), "-o", run)
    _tool(bindir, "intusph-sph", run, "--no-vtu", "--quiet", *solver)
    bubble = Table(os.path.join(run, "bubble.csv"))
    inserted = float(Table(os.path.join(run, "diagnostics.csv"))["inserted_mass"][-1])
    patel = os.path.join(out, "patel_growth_2d.csv")
    _tool(bindir, "intusph-analytic", "patel", "--gas", "mass_supply", "--gas-eos", "linear", "--gas-sound-speed", "30",
          "--gas-rho0", "1.9", "--Pa", "0", "--dimension", "2", "--R0", repr(float(bubble["radius_volume"][0])),
          "--gas-mass", repr(float(bubble["gas_mass"][0])), "--supply-mass", repr(inserted), "--supply-time", "0.05",
          "--eta", "10", "--sigma", "0.5", "--end", "0.05", "--every", "0.001", "-o", patel)
    radius(run, analytic=patel, output=out)
    ref = analytic_array(patel)
    window = (bubble["time"] >= 0.01 - 1e-9) & (bubble["time"] <= 0.05 + 1e-6)
    theory = np.interp(bubble["time"][window], ref[:, 0], ref[:, 1])
    worst = max(np.abs(bubble[name][window] / theory - 1).max() for name in ("radius_interface", "radius_volume"))
    rows.append(("Bubble growth 2-D by gas insertion, dx/R = 0.2 (Table 6.2)", "6.19-6.21",
                 "radius within 5 % of Patel (same gas EoS and supply), 0.01-0.05 s, no time shift",
                 f"{100 * worst:.2f} %", worst < 0.05, "radius.png"))
    # The growth rate of the same run: slopes of R(t) over the window, fitted by least squares.
    t = bubble["time"][window]
    slope = {name: np.polyfit(t, bubble[name][window], 1)[0] for name in ("radius_interface", "radius_volume")}
    slope_theory = np.polyfit(t, theory, 1)[0]
    rate = {name: value / slope_theory - 1 for name, value in slope.items()}
    rows.append(("Bubble growth 2-D, growth rate with the thesis's shifting, dx/R = 0.2", "6.19-6.21",
                 "dR/dt within 15 % of Patel, 0.01-0.05 s (interface and volume radii)",
                 f"interface {100 * rate['radius_interface']:+.0f} %, volume {100 * rate['radius_volume']:+.0f} %",
                 max(abs(v) for v in rate.values()) < 0.15, "radius.png"))

    # 8. Chapter 3: the expansion ratios of Tables 3.1-3.5 with the default (fitted) data, one
    # row per table against issue 12's targets, and every specimen in one scatter plot.
    tables_csv = os.path.join(out, "tables.csv")
    _tool(bindir, "intusph-analytic", "tables", "-o", tables_csv)
    specimens = analytic_rows(tables_csv)
    plots.expansion_scatter(
        [("thesis", "s", column(specimens, "thesis_E")), ("Zhang et al.", "^", column(specimens, "zhang_E")),
         ("intusph", "o", column(specimens, "ours_E"))], column(specimens, "measured_E"),
        "Tables 3.1-3.5: predicted against measured expansion ratio", os.path.join(out, "tables.png"))
    for table, title, validation in chapter3_tables():
        rows_t = [r for r in specimens if r["heating"] == table]
        m = chapter3_scores(rows_t)
        ok = m["ours_measured"] <= m["thesis_measured"] + 5 and (not validation or m["ours_thesis"] <= 10)
        target = ("against the thesis's column at most 10 %, " if validation else "") + \
            f"against measured within 5 points of the thesis's {m['thesis_measured']:.1f} %"
        rows.append((f"{title} ({'validation' if validation else 'training'} table, default data)", "3.x",
                     target, f"{m['ours_thesis']:.1f} % against the thesis's column, "
                     f"{m['ours_measured']:.1f} % against measured", ok, "tables.png"))

    # The thesis's trend within each fire: the expansion ratio falls as the DFT rises.
    trends = dft_trends(specimens)
    wrong = [h for h, (ours, thesis) in trends.items() if (ours > 0) != (thesis > 0)]
    rows.append(("Tables 3.1-3.5: the expansion ratio against the DFT within each fire (default data)", "3.x",
                 "the slope of E in DFT of the thesis's sign in every table",
                 ", ".join(f"{h} {ours:+.1f} (thesis {thesis:+.1f}) per mm" for h, (ours, thesis) in trends.items()),
                 not wrong, "tables.png"))

    # 8. Orifice bubble (Section 6.3), the coarse case, to 0.75 ms (skipped in quick mode).
    if not quick:
        run = os.path.join(runs, "orifice_coarse")
        _tool(bindir, "intusph-gen", os.path.join(cases, "orifice_bubble_3d_2mm_coarse", "case.yaml"), "-o", run)
        _tool(bindir, "intusph-sph", run, "--quiet", *solver)
        dp = 253312.5 - (101325 + 1000 * 9.81 * 0.030)  # reservoir over 1 atm + 30 mm of water
        orifice(run, dp=dp, output=out)
        with open(os.path.join(out, "orifice.csv")) as f:
            last = list(csv.DictReader(f))[-1]
        speed, theory = float(last["growth_speed_m_s"]), float(last["rayleigh_plesset_speed_m_s"])
        rows.append(("Orifice bubble, 3-D, dx = 2 mm, 30 mm chambers (Section 6.3)", "6.14-6.16",
                     "hemisphere growth speed (0.5-0.75 ms) within 20 % of Rayleigh-Plesset at equal radius",
                     f"{speed:.2f} m/s against {theory:.2f} ({100 * (speed / theory - 1):+.0f} %)",
                     abs(speed / theory - 1) < 0.2, "orifice.png"))

    # 9. The coating (docs/coating-expansion.md): one 2-D cell against the analytic cylinder;
    # without --quick, the layer against the analytic cells, its heating-rate order and its
    # insensitivity to the nucleation density.
    rows += coating_rows(bindir, cases, runs, out, quick, solver)

    # Markdown and HTML twins.
    made = _provenance(bindir, runs, quick, precision)
    misses = sum(1 for r in rows if not r[4])
    md = ["# intusph validation report", "", f"Made by {made}.", "",
          f"{len(rows) - misses} pass, {misses} miss.", "", "| case | thesis figure | target | ours | result |", "|---|---|---|---|---|"]
    html = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>intusph validation report</title>",
            "<style>body{font-family:sans-serif;max-width:1000px;margin:auto}table{border-collapse:collapse}"
            "td,th{border:1px solid #999;padding:4px 8px}.pass{color:#060}.miss{color:#a00}img{max-width:100%}</style>",
            f"</head><body><h1>intusph validation report</h1><p>Made by {made}.</p>"
            f"<p>{len(rows) - misses} pass, {misses} miss.</p><table><tr><th>case</th><th>thesis figure</th>"
            "<th>target</th><th>ours</th><th>result</th></tr>"]
    for case_name, figure, target, ours, ok, image in rows:
        verdict = "pass" if ok else "miss"
        md.append(f"| {case_name} | {figure} | {target} | {ours} | {verdict} |")
        html.append(f"<tr><td>{case_name}</td><td>{figure}</td><td>{target}</td><td>{ours}</td>"
                    f"<td class='{verdict}'>{verdict}</td></tr>")
    html.append("</table>")
    md.append("")
    for image in dict.fromkeys(r[5] for r in rows if r[5] and r[5] != "-"):
        md.append(f"![{image}]({image})")
        html.append(f"<h2>{image}</h2><img src='{image}' alt='{image}'>")
    html.append("<h2>slice.png</h2><img src='slice.png' alt='slice'></body></html>")
    md.insert(6, "![the report at a glance](index.png)")
    md.insert(7, "")
    html.insert(2, "<img src='index.png' alt='the report at a glance'>")
    plots.report_table(rows, os.path.join(out, "index.png"))
    write_text(os.path.join(out, "report.md"), "\n".join(md) + "\n")
    write_text(os.path.join(out, "index.html"), "\n".join(html) + "\n")
    for r in rows:
        print(f"{'pass' if r[4] else 'MISS'}  {r[0]}: {r[3]} (target {r[2]})")
    print(f"report: {len(rows) - misses} pass, {misses} miss; {made}")
    print(f"report: {os.path.join(out, 'index.html')} and report.md")
    return rows
