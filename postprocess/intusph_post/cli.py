"""The command line: one parser, one-line errors with exit status 2."""
import argparse
import errno
import os
import sys

from . import __doc__ as package_doc
from .runs import OutputError, PostError
from .commands import analytic_plot, compare_sphysics, decay, expansion, film, front, laplace, merge, orifice, profile, radius, slice_images
from .report import report


def toolkit_layout():
    """(bin, cases, reference) folders: $INTUSPH_SHARE (an installed share/intusph) if set;
    else an installed toolkit, PREFIX/share/intusph/python/ holding this package beside
    ../cases and ../reference, with the executables in PREFIX/bin; else a source checkout,
    postprocess/ beside cases/, tests/reference/ and build/bin/."""
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # the package's folder
    share = os.environ.get("INTUSPH_SHARE")
    if not share and os.path.basename(here) == "python" and os.path.isdir(os.path.join(here, "..", "cases")):
        share = os.path.join(here, "..")
    if share:
        share = os.path.abspath(share)
        return (os.path.abspath(os.path.join(share, "..", "..", "bin")), os.path.join(share, "cases"),
                os.path.join(share, "reference"))
    root = os.path.abspath(os.path.join(here, ".."))
    found = os.path.join(root, "build", "bin"), os.path.join(root, "cases"), os.path.join(root, "tests", "reference")
    if not os.path.isdir(found[1]):
        # A copy installed by pip: the toolkit whose intusph-sph is on PATH.
        import shutil
        solver = shutil.which("intusph-sph")
        share = os.path.join(os.path.dirname(solver), "..", "share", "intusph") if solver else ""
        if share and os.path.isdir(share):
            share = os.path.abspath(share)
            return os.path.dirname(solver), os.path.join(share, "cases"), os.path.join(share, "reference")
    return found


def surface_height(text):
    """--hydrostatic [H]: a height in metres, or "case" (the run's hydrostatic_surface)."""
    if text == "case":
        return text
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a surface height in m, got '{text}'")


def plane_argument(text):
    """--plane AXIS=VALUE, e.g. y=0.023."""
    axis, sep, value = text.partition("=")
    try:
        if sep and axis in ("x", "y", "z"):
            float(value)
            return text
    except ValueError:
        pass
    raise argparse.ArgumentTypeError(f"expected AXIS=VALUE with AXIS x, y or z (e.g. y=0.023), got '{text}'")


class OneLineParser(argparse.ArgumentParser):
    """Bad options are one line and exit status 2, as for the other intusph tools."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def main(argv=None):
    parser = OneLineParser(prog="intusph-post", description=package_doc.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("compare-sphysics", help="differences against an original SPHysics run, per output time")
    c.add_argument("run")
    c.add_argument("reference")
    c.add_argument("--box", type=float, help="length scale of the tolerance (m); default: the larger box side of the reference INDAT")
    c.add_argument("--threshold", type=float, default=1e-4, help="agreement tolerance as a fraction of the box (default 1e-4)")
    c.add_argument("--check", action="store_true",
                   help="exit 2 unless every snapshot agrees within the tolerance, the step counts within 1 %% and the deactivated particles match")
    c.set_defaults(func=compare_sphysics)
    l = sub.add_parser("laplace", help="pressure jump and L2 norm for static drops / bubbles")
    l.add_argument("runs", nargs="+")
    l.add_argument("--sigma", type=float, help="surface tension (N/m); default: the drop's pair in params.yaml")
    l.add_argument("--radius", type=float, help="drop radius (m); default: the drop's circle or sphere in the run's case.yaml")
    l.add_argument("--centre", type=lambda s: [float(v) for v in s.split(",")],
                   help="drop centre x,z (2-D) or x,y,z (m); default: from the run's case.yaml")
    l.add_argument("--phase", help="the drop's phase name; default: the surface-tension partner of the wall phase")
    l.add_argument("--fraction", type=float, default=0.5, help="average over this last fraction of the snapshots")
    l.set_defaults(func=laplace)
    o = sub.add_parser("orifice", help="bubble at a submerged orifice: gas volume above the plate, height, radius")
    o.add_argument("run")
    o.add_argument("--phase", help="the gas phase (name or id); default: the run's reservoir phase")
    o.add_argument("--plate", type=float, help="z of the plate's upper face (m); found from the walls if left out")
    o.add_argument("--dp", type=float, help="gas overpressure over the liquid at the plate (Pa): adds the Rayleigh-Plesset hemisphere")
    o.add_argument("--orifice-radius", type=float, help="initial radius for the Rayleigh-Plesset curve (m); default: the plate's hole in the run's case.yaml")
    o.add_argument("--rho", type=float, help="liquid density (kg/m^3); default: rho0 of the gas's surface-tension partner")
    o.add_argument("--sigma", type=float, help="surface tension (N/m); default: that pair's sigma in params.yaml")
    o.set_defaults(func=orifice)
    p = sub.add_parser("profile", help="a field along a line through the domain")
    p.add_argument("run")
    p.add_argument("--line", choices=list("xyz"), default="z")
    p.add_argument("--at", required=True, help="the other coordinates of the line, e.g. 0.25 (2-D) or 0.1,0.1")
    p.add_argument("--field", default="pressure", choices=["pressure", "density", "speed", "temperature"])
    p.add_argument("--time", type=float)
    p.add_argument("--width", type=float, default=0.5, help="half-width of the line, in h")
    p.add_argument("--hydrostatic", type=surface_height, nargs="?", const="case", metavar="H",
                   help="draw rho0 g (H - z), rho0 and g from the run; H the surface height (m), "
                        "or the case's hydrostatic_surface if no value is given")
    p.add_argument("--erfc", action="store_true",
                   help="with --field temperature: draw the half-space solution T0 + (Tw - T0) erfc(s / 2 sqrt(alpha t)) "
                        "from the wall face the line starts at, Tw, T0 and alpha = k / (rho0 c) from the run, "
                        "and print its L2 error")
    p.set_defaults(func=profile)
    f = sub.add_parser("front", help="dam-break front against experimental data")
    f.add_argument("run")
    f.add_argument("--data", required=True, help="CSV time_s,front_x_m")
    f.set_defaults(func=front)
    s = sub.add_parser("slice", help="particle images of a slice")
    s.add_argument("run")
    s.add_argument("--plane", default="y=0", type=plane_argument)
    s.add_argument("--times")
    s.add_argument("--field", default="phase", choices=["phase", "pressure", "density"])
    s.set_defaults(func=slice_images)
    ra = sub.add_parser("radius", help="bubble radius and growth rate (bubble.csv) against the analytic solution")
    ra.add_argument("run")
    ra.add_argument("--analytic", help="CSV from intusph-analytic patel to compare with")
    ra.set_defaults(func=radius)
    fi = sub.add_parser("film", help="two growing bubbles: melt film between them, time of contact, merging")
    fi.add_argument("run")
    fi.add_argument("--phases", default="1,2", help="the two bubble phases (ids, default 1,2)")
    fi.set_defaults(func=film)
    de = sub.add_parser("decay", help="Taylor-Green kinetic-energy decay (diagnostics.csv) against theory")
    de.add_argument("run")
    de.add_argument("--re", type=float, default=100.0, help="Reynolds number U L / nu")
    de.set_defaults(func=decay)
    ex = sub.add_parser("expansion", help="a coating's expansion E(t) (bubble_gas) against intusph-analytic's cells on the same inputs, with the bubble count and sizes")
    ex.add_argument("run")
    ex.add_argument("--no-analytic", action="store_true", help="draw the run alone")
    ex.set_defaults(func=expansion)
    an = sub.add_parser("analytic", help="plot a CSV written by intusph-analytic")
    an.add_argument("csv_path", metavar="FILE.csv")
    an.add_argument("--columns", help="comma-separated columns against the first (default: the main one)")
    an.set_defaults(func=analytic_plot)
    bin_dir, cases_dir, reference_dir = toolkit_layout()
    ex.add_argument("--bin", dest="bin_dir", default=bin_dir, help=f"where intusph-analytic is (default {bin_dir})")
    m = sub.add_parser("merge", help="a distributed run's .pvtu snapshots as one .vtu each (the one-process layout)")
    m.add_argument("run", help="run directory")
    m.set_defaults(func=merge)
    r = sub.add_parser("report", help="run the coarse validation suite and write report/index.html and report.md")
    r.add_argument("--bin", dest="bin_dir", default=bin_dir, help=f"where the intusph executables are (default {bin_dir})")
    r.add_argument("--cases", default=cases_dir, help=f"the shipped case folders (default {cases_dir})")
    r.add_argument("--reference", default=reference_dir,
                   help=f"the SPHysics and experimental reference data (default {reference_dir})")
    r.add_argument("--quick", action="store_true", help="shorter runs, no dam-break front")
    r.add_argument("--precision", choices=["double", "float"], default="double",
                   help="the solver's precision for every run (default double)")
    r.set_defaults(func=report)
    for p_ in (c, l, o, p, f, s, ra, fi, de, ex, an, r):
        p_.add_argument("-o", "--output", help="directory for CSV and PNG (default RUNDIR/post; report: ./report)")
    args = parser.parse_args(argv)
    # Each subcommand is a plain function of keyword arguments (the Python API calls the same).
    options = {k: v for k, v in vars(args).items() if k not in ("func", "command")}
    try:
        args.func(**options)
    except OutputError as e:  # an output that could not be written (the earlier one kept)
        print(f"intusph-post: error: {e}", file=sys.stderr)
        return 4
    except PostError as e:
        print(f"intusph-post: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        where = f"{e.filename}: " if e.filename else ""
        print(f"intusph-post: error: {where}{e.strerror or e}", file=sys.stderr)
        return 4 if e.errno in (errno.ENOSPC, errno.EROFS, errno.EDQUOT) else 2
    except Exception as e:  # a run this tool cannot read: one line, never a traceback
        print(f"intusph-post: failed: {type(e).__name__}: {e}", file=sys.stderr)
        return 3
    return 0
