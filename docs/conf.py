# Sphinx configuration of the intusph documentation (Markdown through MyST).
# Built by docs/build (warnings are errors); the page of case-file keys is generated here from
# `intusph-gen --list-keys` of the build the docs describe (INTUSPH_BIN, default ../build/bin).
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "postprocess"))  # the Python API's reference

project = "intusph"
author = "the intusph developers"
release = "0.1.0"
# MyST for the Markdown pages; autodoc for the Python API page, from the package's docstrings
# (plain prose: no Google or NumPy docstring extension needed). The build runs under
# /usr/bin/python3, which has Debian's vtk, so the package imports as it does for a user.
extensions = ["myst_parser", "sphinx.ext.autodoc"]
source_suffix = {".md": "markdown"}
master_doc = "index"
exclude_patterns = ["_build", "figures/**"]
myst_heading_anchors = 3
html_theme = "alabaster"
html_theme_options = {"page_width": "1100px"}  # the wide tables of results need it
autodoc_member_order = "bysource"  # a class's members in the order the source explains them


def case_keys_page():
    """_generated/case-keys.md: every key intusph-gen accepts, from the build's own schema."""
    bin_dir = os.environ.get("INTUSPH_BIN", os.path.join(here, "..", "build", "bin"))
    tool = os.path.join(bin_dir, "intusph-gen")
    try:
        listing = subprocess.run([tool, "--list-keys"], capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError) as e:
        raise RuntimeError(f"docs: {tool} --list-keys failed ({e}); build the project first or set INTUSPH_BIN")
    os.makedirs(os.path.join(here, "_generated"), exist_ok=True)
    text = ("# Case-file keys\n\nEvery key of a case file (and of `--set KEY=VALUE`), with its type, default and "
            "meaning, as `intusph-gen --list-keys` prints it for this build. Generated when the documentation "
            "is built.\n\n```text\n" + listing + "```\n")
    path = os.path.join(here, "_generated", "case-keys.md")
    if not os.path.exists(path) or open(path).read() != text:
        with open(path, "w") as f:
            f.write(text)


case_keys_page()
