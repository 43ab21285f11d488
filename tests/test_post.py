"""intusph-post on small runs made here: every subcommand writes its CSV and PNG, and the
numbers in them agree with an independent reading of the solver's own output."""
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy as np

BIN = sys.argv[1]
SOURCE = sys.argv[2]
REFERENCE = os.path.join(SOURCE, "tests", "reference")
sys.path.insert(0, os.path.join(SOURCE, "postprocess"))
import intusph_post  # noqa: E402


def run(*args):
    result = subprocess.run(list(args), capture_output=True, text=True)
    if result.returncode != 0:
        raise AssertionError(f"{' '.join(args)} failed:\n{result.stdout}\n{result.stderr}")
    return result.stdout


class PostTests(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="intusph-post-")
        cls.drop = os.path.join(cls.tmp, "drop")
        run(os.path.join(BIN, "intusph-gen"), os.path.join(SOURCE, "cases", "static_drop_water_water_2d_dxR025", "case.yaml"), "-o", cls.drop)
        run(os.path.join(BIN, "intusph-sph"), cls.drop, "--quiet")

    @classmethod
    def tearDownClass(cls):
        # The scratch runs go with the tests (INTUSPH_KEEP_TEST_DIRS=1 keeps them for a look).
        if os.environ.get("INTUSPH_KEEP_TEST_DIRS"):
            print(f"test folder kept: {cls.tmp}", file=sys.stderr)
        else:
            shutil.rmtree(cls.tmp, ignore_errors=True)

    def rows(self, path):
        with open(path) as f:
            return list(csv.DictReader(f))

    def test_snapshots_carry_their_time_and_phase_names_for_paraview(self):
        # Each VTU holds its time as the TimeValue field data ParaView reads (a file opened
        # alone still has it), the phase names by id, and the free-surface flag as integers.
        import vtk
        import xml.etree.ElementTree as ET
        rundir = os.path.join(self.tmp, "fielddata")
        run(os.path.join(BIN, "intusph-gen"), os.path.join(SOURCE, "cases", "static_bubble_water_air_2d_dxR025", "case.yaml"), "-o", rundir)
        run(os.path.join(BIN, "intusph-sph"), rundir, "--quiet", "--end", "0.004")
        entries = ET.parse(os.path.join(rundir, "output", "particles.pvd")).getroot().iter("DataSet")
        entries = [(float(e.get("timestep")), e.get("file")) for e in entries]
        self.assertGreater(len(entries), 1)
        for time, name in entries:
            reader = vtk.vtkXMLUnstructuredGridReader()
            reader.SetFileName(os.path.join(rundir, "output", name))
            reader.Update()
            grid = reader.GetOutput()
            fields = grid.GetFieldData()
            self.assertAlmostEqual(fields.GetArray("TimeValue").GetValue(0), time, places=12)
            phases = fields.GetAbstractArray("phase_names")
            self.assertEqual([phases.GetValue(k) for k in range(phases.GetNumberOfValues())][:2], ["water", "air"])
            flag = grid.GetPointData().GetArray("free_surface")
            self.assertEqual(flag.GetDataTypeAsString(), "int")

    def test_open_run_gives_every_output_with_its_units(self):
        r = intusph_post.open_run(self.drop)
        self.assertEqual((r.name, r.dimension), ("static_drop_water_water_2d_dxR025", 2))
        self.assertEqual(r.phase_names, {0: "water", 1: "drop"})
        self.assertEqual(r.params["spacing"], 0.005)
        self.assertEqual(r.case["fluid"][1]["phase"], "drop")
        d = r.diagnostics
        # Every column of diagnostics.csv names its unit, or is a count, a name or a ratio.
        self.assertEqual(d.column_name("time"), "time_s")
        self.assertEqual((d.unit("time"), d.unit("p_max"), d.unit("rho_min"), d.unit("kinetic_energy")),
                         ("s", "Pa", "kg/m^3", "J"))
        self.assertEqual([n for n in d.names if not d.units[n]],
                         ["step", "dt_limit", "fluid", "boundary", "inactive", "inserted_particles"])
        self.assertTrue(np.all(np.diff(d["time"]) > 0))
        self.assertEqual(int(d["step"][-1]), r.summary["steps"])
        with self.assertRaises(KeyError):
            d["no_such_column"]
        snaps = r.snapshots
        self.assertEqual(snaps[0].time, 0.0)
        last = r.snapshot_at(1e9).read()
        for name in ("x", "velocity", "pressure", "id", "free_surface", "divergence_of_position"):
            self.assertIn(name, last)
        self.assertEqual(len(last["id"]), int(d["fluid"][-1] + d["boundary"][-1]))
        self.assertIsNone(r.bubbles)
        with self.assertRaises(intusph_post.PostError):
            intusph_post.open_run(self.tmp)

    def test_laplace_matches_an_independent_reading(self):
        out = os.path.join(self.tmp, "laplace")
        # Sigma, the drop's phase, centre and radius all come from the run.
        run(os.path.join(BIN, "intusph-post"), "laplace", self.drop, "--fraction", "0.2", "-o", out)
        row = self.rows(os.path.join(out, "laplace.csv"))[0]
        self.assertTrue(os.path.getsize(os.path.join(out, "laplace.png")) > 10000)
        self.assertAlmostEqual(float(row["young_laplace_Pa"]), 25.0)
        # Independent: mean pressure inside minus outside over the same snapshots.
        snaps = intusph_post.snapshots(self.drop)
        snaps = snaps[int(len(snaps) * 0.8):]
        h = float(intusph_post.read_params(self.drop)["smoothing_length"])
        jumps = []
        for _, path in snaps:
            p = intusph_post.read_vtu(path)
            d = np.hypot(p["x"][:, 0] - 0.05, p["x"][:, 2] - 0.05)
            fluid = p["kind"] == 0
            far = (np.abs(p["x"][:, 0] - 0.05) < 0.05 - 2 * h) & (np.abs(p["x"][:, 2] - 0.05) < 0.05 - 2 * h)
            jumps.append(p["pressure"][fluid & (d < 0.02 - 2 * h)].mean() - p["pressure"][fluid & (d > 0.02 + 2 * h) & far].mean())
        self.assertAlmostEqual(float(row["jump_Pa"]), float(np.mean(jumps)), places=9)
        self.assertLess(abs(float(row["relative_error"])), 0.125)

    def test_laplace_reads_an_off_centre_drop_from_its_run(self):
        # Another drop than the thesis's (R = 25 mm off the box centre): the geometry comes from
        # the run's case.yaml, never from defaults that fit Table 6.1.
        text = open(os.path.join(SOURCE, "cases", "static_drop_water_water_2d_dxR025", "case.yaml")).read()
        text = text.replace("circle: {centre: [0.05, 0.05], radius: 0.02}", "circle: {centre: [0.045, 0.055], radius: 0.025}")
        text = text.replace("end: 0.1,", "end: 0.02,")
        case = os.path.join(self.tmp, "off_centre.yaml")
        with open(case, "w") as f:
            f.write(text)
        drop = os.path.join(self.tmp, "off_centre")
        run(os.path.join(BIN, "intusph-gen"), case, "-o", drop)
        run(os.path.join(BIN, "intusph-sph"), drop, "--quiet")
        out = os.path.join(self.tmp, "laplace_off_centre")
        printed = run(os.path.join(BIN, "intusph-post"), "laplace", drop, "--fraction", "0.5", "-o", out)
        self.assertIn("R = 0.025 m at (0.045, 0, 0.055)", printed)
        row = self.rows(os.path.join(out, "laplace.csv"))[0]
        self.assertAlmostEqual(float(row["young_laplace_Pa"]), 0.5 / 0.025)
        snaps = intusph_post.snapshots(drop)
        snaps = snaps[int(len(snaps) * 0.5):]
        h = 1.3 * 0.005
        jumps = []
        for _, path in snaps:
            p = intusph_post.read_vtu(path)
            x, z = p["x"][:, 0], p["x"][:, 2]
            d = np.hypot(x - 0.045, z - 0.055)
            fluid = p["kind"] == 0
            far = (x > 2 * h) & (x < 0.1 - 2 * h) & (z > 2 * h) & (z < 0.1 - 2 * h)
            jumps.append(p["pressure"][fluid & (d < 0.025 - 2 * h)].mean() - p["pressure"][fluid & (d > 0.025 + 2 * h) & far].mean())
        self.assertAlmostEqual(float(row["jump_Pa"]), float(np.mean(jumps)), places=9)
        # A run that does not say which phase is the drop is asked for it, not guessed.
        with self.assertRaises(AssertionError):
            run(os.path.join(BIN, "intusph-post"), "laplace", drop, "--phase", "nothing", "-o", out)

    def test_orifice_reads_its_setting_from_the_run(self):
        # Another orifice than the thesis's (via intusph-gen --set): the hole, sigma and the
        # liquid's rho0 come from the run, not from defaults that fit Section 6.3.
        run_dir = os.path.join(self.tmp, "orifice_setting")
        run(os.path.join(BIN, "intusph-gen"), os.path.join(SOURCE, "cases", "orifice_bubble_3d_2mm_coarse", "case.yaml"),
            "--set", "walls.plates.0.hole.radius=0.004", "--set", "surface_tension.0.sigma=0.05",
            "--set", "phases.0.rho0=950", "-o", run_dir)
        setting = intusph_post.orifice_setting(run_dir)
        self.assertEqual((setting["gas"], setting["gas_id"], setting["liquid"]), ("air", 1, "water"))
        self.assertEqual((setting["orifice_radius"], setting["sigma"], setting["rho"]), (0.004, 0.05, 950.0))
        self.assertEqual(intusph_post.orifice_setting(run_dir, "0")["gas"], "water")
        with self.assertRaises(intusph_post.PostError):
            intusph_post.orifice_setting(run_dir, "nitrogen")

    def test_rayleigh_plesset_metrics_agree_with_each_other_and_the_inertial_limit(self):
        # Two independent routes to the same hemisphere: the speed metric is the energy integral
        # of Rayleigh-Plesset, the radius metric integrates the ODE by RK4. Their R'(R) must
        # agree, and far from r0 without tension R' tends to sqrt(2 dp / (3 rho)).
        r0, dp, rho, sigma = 0.003, 1.5e5, 1000.0, 0.0728
        t = np.linspace(0.0, 2e-3, 201)
        R = intusph_post.rayleigh_hemisphere(r0, dp, rho, sigma, t)
        speed_fd = np.gradient(R, t)
        for k in (50, 100, 150, 199):
            self.assertAlmostEqual(speed_fd[k] / intusph_post.rayleigh_plesset_speed(r0, dp, rho, sigma, R[k]), 1.0, delta=2e-3)
        self.assertAlmostEqual(intusph_post.rayleigh_plesset_speed(r0, dp, rho, 0.0, 1e3 * r0) / math.sqrt(2 * dp / (3 * rho)),
                               1.0, places=6)

    def test_plate_top_finds_the_plate_inside_the_container(self):
        # An open-topped container of wall particles (two layers, dx = 1 mm, as the orifice
        # cases) with a plate at z = 20-22 mm inside it: the metric returns the plate's top
        # layer, not the side walls or the floor.
        dx = 0.001
        axis = np.arange(0.0, 0.0305, dx)
        X, Y, Z = np.meshgrid(axis, axis, axis, indexing="ij")
        x = np.column_stack([X.ravel(), Y.ravel(), Z.ravel()])
        shell = np.any((x[:, :2] < 1.5 * dx) | (x[:, :2] > axis[-1] - 1.5 * dx), axis=1) | (x[:, 2] < 1.5 * dx)
        plate = (np.abs(x[:, 2] - 0.021) < 1.1 * dx) & ~shell
        kind = np.where(shell | plate, 1, 0)
        self.assertAlmostEqual(intusph_post.plate_top({"x": x, "kind": kind}, dx), 0.022, places=9)
        with self.assertRaises(intusph_post.PostError):
            intusph_post.plate_top({"x": x, "kind": np.where(shell, 1, 0)}, dx)

    def test_chapter3_scores_against_a_hand_calculation(self):
        rows = [dict(measured_E="20", thesis_E="22", ours_E="15"), dict(measured_E="40", thesis_E="38", ours_E="50")]
        m = intusph_post.chapter3_scores(rows)
        self.assertAlmostEqual(m["ours_measured"], 100 * (5 / 20 + 10 / 40) / 2, places=12)   # 25 %
        self.assertAlmostEqual(m["thesis_measured"], 100 * (2 / 20 + 2 / 40) / 2, places=12)  # 7.5 %
        self.assertAlmostEqual(m["ours_thesis"], 100 * (7 / 22 + 12 / 38) / 2, places=12)
        self.assertEqual([t for t, _, validation in intusph_post.chapter3_tables() if validation], ["fast", "cone65"])

    def test_hydrostatic_layer_error_reads_the_tank_from_its_run(self):
        # The tank changed with --set (coarser spacing, a lighter liquid, weaker gravity): the
        # metric takes rho0, g, h and H from the run, not from the shipped tank's numbers.
        tank = os.path.join(self.tmp, "tank")
        run(os.path.join(BIN, "intusph-gen"), os.path.join(SOURCE, "cases", "hydrostatic_tank_2d", "case.yaml"),
            "--set", "spacing=0.02", "--set", "phases.0.rho0=800", "--set", "gravity=[0, -5]", "-o", tank)
        run(os.path.join(BIN, "intusph-sph"), tank, "--quiet", "--steps", "1")
        got = intusph_post.hydrostatic_layer_error(tank, 0.0)
        # Independent: every fluid particle between 2h above the floor and 2h below H = 0.5 m,
        # in 8 layers, against 800 * 5 * (0.5 - z).
        h, H, rho_g = 1.3 * 0.02, 0.5, 800.0 * 5.0
        snaps = intusph_post.snapshots(tank)
        self.assertEqual(len(snaps), 1)  # PART_0000: one snapshot, nothing to time-average
        for _, path in snaps:
            p = intusph_post.read_vtu(path)
            z = p["x"][:, 2]
            sel = (p["kind"] == 0) & (z > 2 * h) & (z < H - 2 * h)
            layer = np.minimum(7, ((z[sel] - 2 * h) / (H - 4 * h) * 8).astype(int))
            err = p["pressure"][sel] - rho_g * (H - z[sel])
            worst = max(abs(err[layer == k].mean()) for k in range(8)) / (rho_g * H)
        self.assertAlmostEqual(got, worst, places=12)
        self.assertLess(got, 0.05)  # the initial state is hydrostatic up to the Tait EoS
        # The profile's hydrostatic line on the same tank: rho0 g from the run, H from the case
        # (no value after --hydrostatic) or from the command line.
        for extra, surface in (([], H), (["0.4"], 0.4)):
            out = os.path.join(self.tmp, f"tank_profile_{len(extra)}")
            run(os.path.join(BIN, "intusph-post"), "profile", tank, "--line", "z", "--at", "0.25", "--hydrostatic", *extra, "-o", out)
            with open(os.path.join(out, "profile_pressure_z.csv")) as f:
                rows = list(csv.DictReader(f))
            self.assertGreater(len(rows), 10)
            for r in rows:
                z = float(r["z_m"])
                self.assertAlmostEqual(float(r["hydrostatic_Pa"]), rho_g * max(surface - z, 0.0), places=6)

    def test_figures_name_the_case_and_the_phases(self):
        self.assertEqual(intusph_post.case_name(self.drop), "static_drop_water_water_2d_dxR025")
        self.assertEqual(intusph_post.phase_names(self.drop), {0: "water", 1: "drop"})

    def test_profile_and_slice(self):
        out = os.path.join(self.tmp, "profile")
        run(os.path.join(BIN, "intusph-post"), "profile", self.drop, "--line", "x", "--at", "0.05", "-o", out)
        rows = self.rows(os.path.join(out, "profile_pressure_x.csv"))
        self.assertGreater(len(rows), 10)
        run(os.path.join(BIN, "intusph-post"), "slice", self.drop, "--plane", "y=0", "--times", "0,0.02", "-o", out)
        self.assertTrue(os.path.getsize(os.path.join(out, "slice.png")) > 10000)

    def test_temperature_profile_against_erfc(self):
        # The half-space at dx 4 mm: wall temperature, initial temperature, diffusivity and
        # the held face all from the run; the printed L2 error recomputed from the CSV.
        heated = os.path.join(self.tmp, "halfspace")
        run(os.path.join(BIN, "intusph-gen"), os.path.join(SOURCE, "cases", "conduction_halfspace_2d", "case.yaml"),
            "-o", heated, "--set", "spacing=0.004")
        run(os.path.join(BIN, "intusph-sph"), heated, "--quiet")
        out = os.path.join(self.tmp, "erfc")
        text = run(os.path.join(BIN, "intusph-post"), "profile", heated, "--field", "temperature", "--line", "z",
                   "--at", "0.02", "--erfc", "-o", out)
        rows = self.rows(os.path.join(out, "profile_temperature_z.csv"))
        self.assertGreater(len(rows), 20)
        for r in rows:  # Tw = 100 C, T0 = 0 C, alpha = 1 / (1000 * 1000) m^2/s, t = 400 s
            self.assertAlmostEqual(float(r["erfc_C"]), 100.0 * math.erfc(float(r["z_m"]) / (2 * math.sqrt(1e-6 * 400))), places=9)
        l2 = math.sqrt(np.mean([(float(r["temperature_C"]) - float(r["erfc_C"])) ** 2 for r in rows])) / 100.0
        self.assertIn(f"L2 error {100 * l2:.3g} % of the jump", text)
        self.assertLess(l2, 0.02)  # measured 0.32 %
        self.assertTrue(os.path.getsize(os.path.join(out, "profile_temperature_z.png")) > 10000)
        # Not a thermal run: one line naming the file.
        with self.assertRaises(AssertionError) as caught:
            run(os.path.join(BIN, "intusph-post"), "profile", self.drop, "--field", "temperature", "--erfc", "--at", "0.05")
        self.assertIn("no point array 'temperature'", str(caught.exception))

    def test_coating_expansion_against_the_analytic_cells(self):
        # The coating case, coarse and short (from 220 C, 30 s): E(t) from diagnostics.csv, the
        # analytic cells run on the run's own inputs (its heating, nuclei, tables), both figures.
        layer = os.path.join(self.tmp, "coating")
        run(os.path.join(BIN, "intusph-gen"), os.path.join(SOURCE, "cases", "coating_expansion_2d", "case.yaml"),
            "-o", layer, "--set", "spacing=5e-5", "--set", "coating.nucleation.radius=8e-5",
            "--set", "time.end=30", "--set", "time.output_interval=10", "--set", "thermal.initial_temperature=220",
            "--set", "thermal.walls.start=220", "--set", "thermal.quasi_steady.top.start=220")
        run(os.path.join(BIN, "intusph-sph"), layer, "--quiet")
        out = os.path.join(self.tmp, "coating_post")
        text = run(os.path.join(BIN, "intusph-post"), "expansion", layer, "-o", out)
        rows = self.rows(os.path.join(out, "expansion.csv"))
        self.assertGreater(len(rows), 5)
        self.assertEqual(float(rows[0]["temperature_C"]), 220.0)
        for r in rows:
            self.assertGreaterEqual(float(r["analytic_printed"]), 0.999)  # relative to 220 C
            self.assertGreater(float(r["analytic_reciprocal"]), 0.999)
        self.assertAlmostEqual(float(rows[0]["analytic_printed"]), 1.0, places=6)
        self.assertIn("analytic reciprocal", text)
        for name in ("expansion.png", "expansion_snapshots.png"):
            self.assertTrue(os.path.getsize(os.path.join(out, name)) > 10000)
        # Not a bubble-gas run: one line naming the file.
        with self.assertRaises(AssertionError) as caught:
            run(os.path.join(BIN, "intusph-post"), "expansion", self.drop)
        self.assertIn("no expansion_ratio column", str(caught.exception))

    def test_compare_sphysics(self):
        ref = os.path.join(REFERENCE, "sphysics2d", "case1_dambreak")
        runs = os.path.join(self.tmp, "case1")
        run(os.path.join(BIN, "intusph-gen"), "--from-sphysics", os.path.join(ref, "Case1.txt"), "-o", runs, "--format", "sphysics")
        run(os.path.join(BIN, "intusph-sph"), runs, "--sphysics-output", "--quiet")
        out = os.path.join(self.tmp, "compare")
        run(os.path.join(BIN, "intusph-post"), "compare-sphysics", runs, ref, "-o", out)
        rows = self.rows(os.path.join(out, "compare_sphysics.csv"))
        self.assertEqual([r["file"] for r in rows][-1], "EPART")
        self.assertEqual(len(rows), 10)
        self.assertLess(float(rows[-1]["max_dx_m"]), 4e-4)
        self.assertTrue(os.path.getsize(os.path.join(out, "compare_sphysics.png")) > 10000)
        # front against Koshizuka & Oka: runs, writes, and the CSV interpolates our run
        data = os.path.join(REFERENCE, "experimental", "dambreak_front_koshizuka_oka_1996.csv")
        run(os.path.join(BIN, "intusph-post"), "front", runs, "--data", data, "-o", out)
        self.assertTrue(os.path.exists(os.path.join(out, "front.png")))

    def test_compare_sphysics_flags_what_differs(self):
        """Against a copy of a reference-matrix cell altered by hand: a particle deactivated in
        one code only is left out of the active maxima and flagged; a snapshot of another step
        is flagged; --check fails naming the cause; the first-divergence report names the row."""
        import gzip
        import shutil
        ref = os.path.join(SOURCE, "tests", "reference", "sphysics2d-matrix", "c02_column_gaussian_shepard_pc_art_sc")
        ours = os.path.join(self.tmp, "altered", "sphysics")
        os.makedirs(ours)
        for name in os.listdir(ref):
            if name.endswith(".gz"):
                with gzip.open(os.path.join(ref, name), "rb") as src, open(os.path.join(ours, name[:-3]), "wb") as dst:
                    shutil.copyfileobj(src, dst)
            else:
                shutil.copy(os.path.join(ref, name), ours)
        nb = intusph_post.read_indat(ref)["nb"]
        row = nb + 10  # a fluid row, 0-based
        epart = np.loadtxt(os.path.join(ours, "EPART"))
        epart[row, :4] = [4.8, 0.0, 0.0, 0.0]  # moved to the trash point here only
        epart[row + 1, 0] += 3e-3  # and a neighbour pushed 3 mm
        np.savetxt(os.path.join(ours, "EPART"), epart, fmt="%16.8E", delimiter="")
        log = open(os.path.join(ours, "sph.out")).read().split("\n")
        at = max(k for k, line in enumerate(log) if "In poute_2D" in line)
        log.insert(at, f" Particle out of limits: {row + 1}   last X position: 0.5   last Z-position: -0.1")
        log = [line.replace("itime =          796", "itime =          797") for line in log]  # PART_0009
        open(os.path.join(ours, "sph.out"), "w").write("\n".join(log))
        out = os.path.join(self.tmp, "altered-post")
        text = run(os.path.join(BIN, "intusph-post"), "compare-sphysics", os.path.dirname(ours), ref, "-o", out)
        rows = {r["file"]: r for r in self.rows(os.path.join(out, "compare_sphysics.csv"))}
        last = rows["EPART"]
        self.assertEqual(last["inactive"], "1")
        self.assertEqual(last["inactive_reference"], "0")
        self.assertIn("deactivated", last["mismatch"])
        self.assertAlmostEqual(float(last["max_dx_m"]), 3e-3, delta=1e-6)  # the trashed row is left out
        self.assertGreater(float(last["max_dx_all_m"]), 4.0)  # but counted among all rows
        self.assertEqual(rows["PART_0001"]["mismatch"], "")
        self.assertIn(f"IPART row {row + 2}", text)
        self.assertEqual((rows["PART_0009"]["itime"], rows["PART_0009"]["itime_reference"]), ("797", "796"))
        self.assertIn("step", rows["PART_0009"]["mismatch"])
        result = subprocess.run([os.path.join(BIN, "intusph-post"), "compare-sphysics", os.path.dirname(ours), ref,
                                 "-o", out, "--check"], capture_output=True, text=True)
        self.assertEqual(result.returncode, 2)
        self.assertIn("deactivated particles differ in EPART", result.stderr)
        self.assertIn("exceeds", result.stderr)

    def test_bad_input_is_one_line_and_exit_2(self):
        empty = os.path.join(self.tmp, "empty-run")
        os.makedirs(os.path.join(empty, "output"))
        with open(os.path.join(empty, "output", "particles.pvd"), "w") as f:
            f.write('<VTKFile type="Collection"><Collection></Collection></VTKFile>\n')
        for args, message in ((["slice", self.drop, "--plane", "q=1"], "expected AXIS=VALUE"),
                              (["slice", empty], "lists no snapshots"),
                              (["profile", self.drop], "the following arguments are required")):
            result = subprocess.run([os.path.join(BIN, "intusph-post")] + args, capture_output=True, text=True)
            self.assertEqual(result.returncode, 2, args)
            self.assertIn(message, result.stderr)
            self.assertEqual(result.stderr.count("\n"), 1, result.stderr)
            self.assertNotIn("Traceback", result.stderr)

    def test_report(self):
        out = os.path.join(self.tmp, "report")
        text = run(os.path.join(BIN, "intusph-post"), "report", "--quick", "--bin", BIN, "--cases", os.path.join(SOURCE, "cases"),
                   "--reference", REFERENCE, "-o", out)
        html = open(os.path.join(out, "index.html")).read()
        md = open(os.path.join(out, "report.md")).read()
        # The table as one picture, linked from both twins.
        self.assertGreater(os.path.getsize(os.path.join(out, "index.png")), 10000)
        self.assertIn("index.png", md)
        for name in ("compare_sphysics.png", "profile_pressure_z.png", "laplace.png", "patel.png", "slice.png"):
            self.assertTrue(os.path.getsize(os.path.join(out, name)) > 10000, name)
            self.assertIn(name, html)
        self.assertEqual(md.count("| pass |") + md.count("| miss |"), 15)
        # It says what made it, counts its misses beside its passes, and printed each row as
        # it was measured.
        self.assertRegex(md, r"Made by intusph \S+ \(commit \S+\); \d{4}-\d\d-\d\d \d\d:\d\d UTC; machine .*; threads .*; quick report")
        self.assertIn(f"{md.count('| pass |')} pass, {md.count('| miss |')} miss.", md)
        self.assertIn("[15] ", text)
        # The growth rate with the thesis's shifting is a row of its own (a known miss).
        self.assertIn("| Bubble growth 2-D, growth rate with the thesis's shifting", md)
        # The coating's cell (the other coating rows need the full report).
        self.assertIn("| Coating: one 2-D cell", md)
        # Chapter 3: one row per table, each scored against measured and the thesis's column,
        # and the 45 specimens in one scatter plot.
        for table in ("Table 3.1", "Table 3.2", "Table 3.3", "Table 3.4", "Table 3.5"):
            self.assertIn(table, md)
        self.assertEqual(md.count("against the thesis's column, "), 5)
        self.assertGreater(os.path.getsize(os.path.join(out, "tables.png")), 10000)
        self.assertIn("Bubble growth 2-D by gas insertion", text)
        self.assertIn("Taylor-Green vortex 2-D", text)
        self.assertIn("Appendix B, closed bubble", text)
        # The table image in the docs (docs/figures/report_index.png) was drawn from the rows in
        # docs/figures/report-quick/report.md: they must be this report's (the same cases and
        # verdicts, every number within 1 %), or the picture has fallen behind the code.
        def table(text):
            return [[c.strip() for c in line.strip("|").split("|")] for line in text.splitlines()
                    if line.startswith("| ") and not line.startswith("| case |")]
        numbers = lambda cell: [float(v) for v in re.findall(r"[-+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?", cell)]
        with open(os.path.join(SOURCE, "docs", "figures", "report-quick", "report.md")) as f:
            shown = table(f.read())
        fresh = table(md)
        self.assertEqual([(r[0], r[4]) for r in shown], [(r[0], r[4]) for r in fresh],
                         "docs/figures/report_index.png is out of date: docs/figures/regenerate report-quick")
        for old, new in zip(shown, fresh):
            a, b = numbers(old[3]), numbers(new[3])
            self.assertEqual(len(a), len(b), (old[3], new[3]))
            for x, y in zip(a, b):
                self.assertLessEqual(abs(x - y), 0.01 * max(abs(x), abs(y)) + 1e-12,
                                     f"{new[0]}: '{old[3]}' in the docs' image, '{new[3]}' now "
                                     "(docs/figures/regenerate report-quick)")

    def test_radius_and_analytic(self):
        bubble = os.path.join(self.tmp, "bubble")
        run(os.path.join(BIN, "intusph-gen"), os.path.join(SOURCE, "cases", "static_bubble_water_air_2d_dxR025", "case.yaml"), "-o", bubble)
        run(os.path.join(BIN, "intusph-sph"), bubble, "--quiet", "--no-vtu", "--end", "0.01")
        patel = os.path.join(self.tmp, "patel.csv")
        run(os.path.join(BIN, "intusph-analytic"), "patel", "-o", patel)
        out = os.path.join(self.tmp, "radius")
        run(os.path.join(BIN, "intusph-post"), "radius", bubble, "--analytic", patel, "-o", out)
        rows = self.rows(os.path.join(out, "radius.csv"))
        tracked = intusph_post.open_run(bubble).bubble
        self.assertEqual(len(rows), len(tracked))
        self.assertEqual(tracked.unit("radius_volume"), "m")
        self.assertAlmostEqual(float(rows[-1]["radius_volume_m"]), tracked["radius_volume"][-1], places=12)
        for name in ("radius.png", "time_step.png"):
            self.assertTrue(os.path.getsize(os.path.join(out, name)) > 10000, name)
        run(os.path.join(BIN, "intusph-post"), "analytic", patel, "-o", out)
        self.assertTrue(os.path.getsize(os.path.join(out, "patel.png")) > 10000)

    def test_decay_fits_an_exact_exponential(self):
        run_dir = os.path.join(self.tmp, "decay_run")
        os.makedirs(run_dir, exist_ok=True)
        with open(os.path.join(run_dir, "diagnostics.csv"), "w") as f:
            f.write("step,time,kinetic_energy\n")
            for k in range(21):
                t = 0.05 * k
                f.write(f"{k},{t},{250.0 * np.exp(-2 * 0.7 * t)!r}\n")
        out = os.path.join(self.tmp, "decay")
        text = run(os.path.join(BIN, "intusph-post"), "decay", run_dir, "--re", "100", "-o", out)
        self.assertIn("velocity decay rate 0.7000 1/s", text)
        rows = self.rows(os.path.join(out, "decay.csv"))
        self.assertAlmostEqual(float(rows[-1]["ke_over_ke0"]), np.exp(-1.4), places=12)
        self.assertAlmostEqual(float(rows[-1]["theory"]), np.exp(-16 * np.pi ** 2 / 100), places=12)
        self.assertTrue(os.path.getsize(os.path.join(out, "decay.png")) > 10000)

    def test_getting_started_fire_engineer_walkthrough(self):
        # Getting started's three commands, run as written (build/bin/ is this build's), and
        # the statement the page quotes is the one the first prints.
        with open(os.path.join(SOURCE, "docs", "getting-started.md")) as f:
            readme = f.read()
        block = readme.split("<!-- runnable: fire-engineer -->")[1].split("<!-- end runnable -->")[0]
        commands = [line for line in block.split("```")[1].splitlines()[1:] if line.strip()]
        self.assertEqual(len(commands), 3)
        folder = os.path.join(self.tmp, "walkthrough")
        os.makedirs(folder)
        printed = []
        for line in commands:
            words = line.split()
            words[0] = os.path.join(os.path.abspath(BIN), os.path.basename(words[0]))
            out = subprocess.run(words, cwd=folder, capture_output=True, text=True)
            self.assertEqual(out.returncode, 0, line + "\n" + out.stderr)
            printed.append(out.stdout + out.stderr)
        statement = next(text for text in printed[0].splitlines() if text.startswith("steel reaches"))
        quoted = " ".join(readme.split("its band, and what it is validated against:")[1].split("```")[1].split())
        self.assertEqual(" ".join(statement.split()), quoted)
        self.assertIn("band", statement)
        self.assertIn("have not been compared with measured records", statement)
        self.assertTrue(os.path.getsize(os.path.join(folder, "steel.png")) > 10000)
        self.assertTrue(os.path.exists(os.path.join(folder, "steel.json")))
        # The band's error is the tables' iso834 row.
        mape = statement.split("model's ")[1].split(" %")[0]
        row = next(text for text in printed[2].splitlines() if text.startswith("iso834 "))
        self.assertEqual(row.split()[3], mape + "%")

    def test_chapter_3_4_figures(self):
        out = os.path.join(self.tmp, "chapter34")
        os.makedirs(out, exist_ok=True)
        for command in (["conductivity", "--rates", "2,100", "--T-end", "600"], ["parametric", "--section-factors", "333",
                        "--dfts", "0.4"], ["insensitivity", "--bubbles", "360,3600"], ["expansion", "--specimen", "B08ISO"]):
            path = os.path.join(out, command[0] + ".csv")
            run(os.path.join(BIN, "intusph-analytic"), *command, "-o", path)
            run(os.path.join(BIN, "intusph-post"), "analytic", path, "-o", out)
            self.assertTrue(os.path.getsize(os.path.join(out, command[0] + ".png")) > 10000, command[0])
        # The fire engineer's figures: each titled from the CSV's own lines, with the limit, its
        # time and band read back from the steel CSV's first line.
        from intusph_post import analytic_figures
        steel = os.path.join(out, "steel.csv")
        for command in (["steel", "--end", "1h", "--dft", "1mm", "--section-factor", "200"],
                        ["fire", "iso834", "--end", "10min"], ["screen", os.path.join(SOURCE, "analytic", "data", "coating.yaml"), "--end", "1h"],
                        ["patel"]):
            path = os.path.join(out, command[0] + ".csv")
            run(os.path.join(BIN, "intusph-analytic"), *command, "-o", path)
            run(os.path.join(BIN, "intusph-post"), "analytic", path, "-o", out)
            self.assertTrue(os.path.getsize(os.path.join(out, command[0] + ".png")) > 10000, command[0])
        run(os.path.join(BIN, "intusph-analytic"), "inverse", steel, "-o", os.path.join(out, "inverse.csv"))
        run(os.path.join(BIN, "intusph-post"), "analytic", os.path.join(out, "inverse.csv"), "-o", out)
        info = intusph_post.analytic_header(steel)
        self.assertEqual(info["kind"], "steel")
        self.assertEqual(info["options"]["--section-factor"], "200")
        limit, t, low, high = analytic_figures.limit_result(info)
        with open(steel.replace(".csv", ".json")) as f:
            summary = json.load(f)
        self.assertEqual(limit, 550.0)
        self.assertAlmostEqual(t, summary["time_to_limit_s"] / 60, delta=0.05)
        self.assertAlmostEqual(low, summary["time_to_limit_band_s"][0] / 60, delta=0.05)
        self.assertAlmostEqual(high, summary["time_to_limit_band_s"][1] / 60, delta=0.05)
        # A CSV whose first line is its provenance (fire has no line of its own) still says
        # which command wrote it.
        self.assertEqual(intusph_post.analytic_kind(os.path.join(out, "fire.csv")), "fire")
        self.assertEqual(analytic_figures.axis_label("radius_m"), "bubble radius (m)")
        self.assertEqual(analytic_figures.legend_name("gas_C"), "gas (fire curve)")
        # The conductivity figure reads the long table: one curve per heating rate.
        rows = intusph_post.analytic_rows(os.path.join(out, "conductivity.csv"))
        self.assertEqual(sorted(intusph_post.group_by(rows, "rate_C_per_min")), ["100", "2"])

    def test_film_between_two_bubbles(self):
        # Synthetic run: two gas rows approaching along x with a melt film that drains.
        import vtk
        from vtk.util.numpy_support import numpy_to_vtk
        run_dir = os.path.join(self.tmp, "film_run")
        os.makedirs(os.path.join(run_dir, "output"), exist_ok=True)
        with open(os.path.join(run_dir, "params.yaml"), "w") as f:
            f.write("smoothing_length: 0.0013\nspacing: 0.001\n")
        entries = []
        for k, gap in enumerate((4, 2, 0, 0)):
            xs = [(-10 + i) * 1e-3 for i in range(10)] + [(gap + i) * 1e-3 for i in range(10)]
            phases = [1] * 10 + [2] * 10
            xs += [(i + 0.5) * 1e-3 for i in range(gap)]  # melt film of `gap` particles
            phases += [0] * gap
            points = vtk.vtkPoints()
            for x in xs:
                points.InsertNextPoint(x, 0.0, 0.025)
            grid = vtk.vtkUnstructuredGrid()
            grid.SetPoints(points)
            n = len(xs)
            for name, values in (("velocity", np.zeros((n, 3))), ("density", np.ones(n)), ("pressure", np.zeros(n)),
                                 ("mass", np.ones(n)), ("phase", np.array(phases, dtype=float)), ("kind", np.zeros(n))):
                array = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
                array.SetName(name)
                grid.GetPointData().AddArray(array)
            writer = vtk.vtkXMLUnstructuredGridWriter()
            name = f"PART_{k:04d}.vtu"
            writer.SetFileName(os.path.join(run_dir, "output", name))
            writer.SetInputData(grid)
            writer.Write()
            entries.append(f'<DataSet timestep="{0.01 * k}" file="{name}"/>')
        with open(os.path.join(run_dir, "output", "particles.pvd"), "w") as f:
            f.write('<VTKFile type="Collection"><Collection>' + "".join(entries) + "</Collection></VTKFile>")
        out = os.path.join(self.tmp, "film")
        text = run(os.path.join(BIN, "intusph-post"), "film", run_dir, "-o", out)
        self.assertIn("the bubbles touch at t = 0.02 s", text)
        self.assertIn("they merge", text)
        rows = self.rows(os.path.join(out, "film.csv"))
        self.assertEqual([int(r["melt_particles_in_film"]) for r in rows], [4, 2, 0, 0])
        self.assertAlmostEqual(float(rows[0]["gap_mm"]), 5.0, places=5)  # float32 points

    def test_bad_input(self):
        result = subprocess.run([os.path.join(BIN, "intusph-post"), "laplace", os.path.join(self.tmp, "nothing"), "--sigma", "0.5"],
                                capture_output=True, text=True)
        self.assertEqual(result.returncode, 2)
        self.assertIn("intusph-post: error:", result.stderr)

    def test_damaged_snapshot_and_unwritable_output(self):
        import shutil
        # A truncated VTU: one line naming the file, exit 2, and none of VTK's own log lines.
        damaged = os.path.join(self.tmp, "damaged")
        shutil.copytree(self.drop, damaged)
        last = intusph_post.open_run(damaged).snapshots[-1].path
        with open(last, "rb") as f:
            head = f.read(3000)
        with open(last, "wb") as f:
            f.write(head)
        result = subprocess.run([os.path.join(BIN, "intusph-post"), "profile", damaged, "--at", "0.05"],
                                capture_output=True, text=True)
        self.assertEqual(result.returncode, 2, result.stderr)
        self.assertEqual(result.stderr.strip().splitlines(),
                         [f"intusph-post: error: {last}: not a readable particle file "
                          "(truncated: an array's data lies past the end of the file)"])
        # An output that cannot be written is exit 4 (a read-only folder: a file in its place).
        blocked = os.path.join(self.tmp, "blocked")
        open(blocked, "w").close()
        result = subprocess.run([os.path.join(BIN, "intusph-post"), "laplace", self.drop, "-o", os.path.join(blocked, "out")],
                                capture_output=True, text=True)
        self.assertEqual(result.returncode, 4, result.stderr)
        self.assertIn("cannot make the output folder", result.stderr)
        # A write that fails midway (a full disk) keeps the earlier output and leaves no .part file.
        out = os.path.join(self.tmp, "full")
        os.makedirs(out)
        with open(os.path.join(out, "laplace.csv"), "w") as f:
            f.write("earlier\n")
        import errno
        from unittest import mock
        real_open = open

        def full_disk(path, mode="r", *args, **kwargs):
            f = real_open(path, mode, *args, **kwargs)
            if "w" in mode:
                f.write = mock.Mock(side_effect=OSError(errno.ENOSPC, "No space left on device"))
            return f
        with mock.patch("builtins.open", full_disk):
            with self.assertRaisesRegex(intusph_post.runs.OutputError, "laplace.csv: cannot write .No space left"):
                intusph_post.runs.write_text(os.path.join(out, "laplace.csv"), "new\n")
        self.assertEqual(os.listdir(out), ["laplace.csv"])
        with open(os.path.join(out, "laplace.csv")) as f:
            self.assertEqual(f.read(), "earlier\n")

    def test_every_fuzzed_vtu_is_one_line_here_too(self):
        """The damaged VTUs the fuzzers found (tests/fuzz/regressions, each once a crash, a
        hang or a runaway allocation in VTK) are refused by intusph-post with one line and
        exit 2, as a snapshot and as a piece of a distributed run's snapshot in a merge, and
        the merge writes nothing. Each runs in its own process, so a crash is a failure."""
        import glob
        import shutil
        regressions = sorted(glob.glob(os.path.join(SOURCE, "tests", "fuzz", "regressions", "vtu_*")))
        self.assertGreaterEqual(len(regressions), 14)
        for path in regressions:
            name = os.path.basename(path)
            with self.subTest(name):
                snapshot = os.path.join(self.tmp, "fuzzed-" + name)
                shutil.copytree(self.drop, snapshot)
                last = intusph_post.open_run(snapshot).snapshots[-1].path
                shutil.copyfile(path, last)
                result = subprocess.run([os.path.join(BIN, "intusph-post"), "profile", snapshot, "--at", "0.05"],
                                        capture_output=True, text=True, timeout=60)
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
                self.assertTrue(result.stderr.startswith(f"intusph-post: error: {last}: "), result.stderr)
                # The same file as the one piece of a distributed run's snapshot.
                run_dir = os.path.join(self.tmp, "pieces-" + name)
                os.makedirs(os.path.join(run_dir, "output", "pieces"))
                shutil.copyfile(path, os.path.join(run_dir, "output", "pieces", "PART_0000_r0000.vtu"))
                with open(os.path.join(run_dir, "output", "PART_0000.pvtu"), "w") as f:
                    f.write('<?xml version="1.0"?>\n<VTKFile type="PUnstructuredGrid" version="1.0">\n'
                            '<PUnstructuredGrid GhostLevel="0"><Piece Source="pieces/PART_0000_r0000.vtu"/>'
                            "</PUnstructuredGrid></VTKFile>\n")
                with open(os.path.join(run_dir, "output", "particles.pvd"), "w") as f:
                    f.write('<?xml version="1.0"?>\n<VTKFile type="Collection"><Collection>'
                            '<DataSet timestep="0" file="PART_0000.pvtu"/></Collection></VTKFile>\n')
                before = sorted(os.listdir(os.path.join(run_dir, "output")))
                result = subprocess.run([os.path.join(BIN, "intusph-post"), "merge", run_dir],
                                        capture_output=True, text=True, timeout=60)
                self.assertEqual(result.returncode, 2, result.stderr)
                self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
                self.assertIn("pieces/PART_0000_r0000.vtu: not a readable particle file", result.stderr)
                self.assertEqual(sorted(os.listdir(os.path.join(run_dir, "output"))), before)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
