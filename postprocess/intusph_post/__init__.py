"""intusph-post: pictures and numbers from intusph runs.

Subcommands (each writes CSV and PNG into --output, default RUNDIR/post):
  compare-sphysics RUNDIR REFDIR   field-by-field differences against an original SPHysics run
  laplace RUNDIR...                pressure jump of static drops / bubbles against Young-Laplace
                                   (drop phase, sigma, centre, radius read from each run)
  orifice RUNDIR                   bubble at a submerged orifice: volume above the plate, height, radius
  profile RUNDIR --line z --at X   a field along a line, with the hydrostatic curve
  front RUNDIR --data CSV          dam-break front against experimental data
  slice RUNDIR --plane y=0.023     particle images of a slice, coloured by phase or a field
  radius RUNDIR [--analytic CSV]   bubble radius and growth rate against intusph-analytic, dt history
  film RUNDIR [--phases 1,2]       two growing bubbles: melt film on the line of centres, contact, merging
  decay RUNDIR [--re 100]          Taylor-Green kinetic-energy decay against exp(-16 pi^2 t / Re)
  analytic FILE.csv                plot a CSV of intusph-analytic (radius, steel temperature, ...)
  report [--quick]                 run the coarse validation suite, write report/index.html + .md

Runs under Debian's /usr/bin/python3 (numpy, matplotlib, vtk, yaml).
"""
from .api import Run, Snapshot, Table, open_run, split_unit
from .runs import PostError, snapshots, read_vtu, read_params, case_name, phase_names, out_dir, write_csv, load_yaml, analytic_array, analytic_header, analytic_kind, analytic_rows, group_by, column, hydrostatic_setting, point3, drop_geometry, orifice_setting, read_part, read_indat, read_sphysics_log
from .metrics import pressure_jump, plate_top, rayleigh_hemisphere, rayleigh_plesset_speed, hydrostatic_layer_error, inactive_rows, chapter3_scores, chapter3_tables
from .plots import save
from .commands import compare_sphysics, laplace, profile, front, film, decay, slice_images, orifice, radius, analytic_plot
from .report import report
from .cli import toolkit_layout, plane_argument, OneLineParser, main

# The package's interface (the tests and scripts use these names).
__all__ = [
    "open_run",
    "Run",
    "Snapshot",
    "Table",
    "split_unit",
    "PostError",
    "snapshots",
    "read_vtu",
    "read_params",
    "case_name",
    "phase_names",
    "out_dir",
    "write_csv",
    "save",
    "load_yaml",
    "point3",
    "drop_geometry",
    "orifice_setting",
    "read_part",
    "read_indat",
    "read_sphysics_log",
    "pressure_jump",
    "plate_top",
    "rayleigh_hemisphere",
    "rayleigh_plesset_speed",
    "hydrostatic_layer_error",
    "inactive_rows",
    "chapter3_scores",
    "chapter3_tables",
    "analytic_array",
    "analytic_header",
    "analytic_kind",
    "analytic_rows",
    "group_by",
    "column",
    "hydrostatic_setting",
    "compare_sphysics",
    "laplace",
    "profile",
    "front",
    "film",
    "decay",
    "slice_images",
    "orifice",
    "radius",
    "analytic_plot",
    "report",
    "toolkit_layout",
    "plane_argument",
    "OneLineParser",
    "main",
]
