"""Every shell block of the README and docs/ marked runnable is run as written, in a scratch
folder where build/bin is this build's and cases/, tests/reference/, analytic/ and
postprocess/ are the checkout's. A block is marked by the lines around it:

    <!-- runnable: NAME -->            or   <!-- runnable: NAME | intusph-sph +--end 0.01 -->
    ```sh
    ...
    ```
    <!-- end runnable -->

"| TOOL +ARGS" (several separated by ';') appends ARGS to each line that runs TOOL: the
quick settings of a long command. Each block runs under `bash -e`; it passes when every
command exits 0. usage: docs_commands.py BUILD_BIN SOURCE_DIR"""
import glob
import os
import re
import shlex
import subprocess
import sys
import tempfile

bin_dir, source = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
pages = [os.path.join(source, "README.md")] + sorted(glob.glob(os.path.join(source, "docs", "*.md")))
marker = re.compile(r"^<!-- runnable: ([\w-]+)(?: \| (.*?))? -->\n```(?:sh|bash)\n(.*?)```\n<!-- end runnable -->", re.S | re.M)
blocks = []
for page in pages:
    text = open(page).read()
    found = marker.findall(text)
    if len(re.findall(r"^<!-- runnable:", text, re.M)) != len(found):
        sys.exit(f"docs_commands: {page}: a runnable marker not followed by a ```sh block and <!-- end runnable -->")
    blocks += [(os.path.relpath(page, source), name, rules, body) for name, rules, body in found]
if not blocks:
    sys.exit("docs_commands: no runnable blocks found")
failures = 0
for page, name, rules, body in blocks:
    extra = {}
    for rule in filter(None, (r.strip() for r in (rules or "").split(";"))):
        tool, _, args = rule.partition(" +")
        extra[tool.strip()] = args.strip()
    lines = []
    for line in body.splitlines():
        words = shlex.split(line, comments=True) if line.strip() else []
        if words and os.path.basename(words[0]) in extra:
            line = line.split(" #")[0].rstrip() + " " + extra[os.path.basename(words[0])]
        lines.append(line)
    with tempfile.TemporaryDirectory(prefix=f"docs-{name}-") as folder:
        os.makedirs(os.path.join(folder, "build"))
        os.symlink(bin_dir, os.path.join(folder, "build", "bin"))
        for entry in ("cases", "analytic", "postprocess", "materials"):
            os.symlink(os.path.join(source, entry), os.path.join(folder, entry))
        os.makedirs(os.path.join(folder, "tests"))
        os.symlink(os.path.join(source, "tests", "reference"), os.path.join(folder, "tests", "reference"))
        env = dict(os.environ, OMP_NUM_THREADS=os.environ.get("OMP_NUM_THREADS", "1"))
        script = "set -euo pipefail\n" + "\n".join(lines) + "\n"
        result = subprocess.run(["bash", "-c", script], cwd=folder, capture_output=True, text=True, env=env)
        verdict = "ok  " if result.returncode == 0 else "FAIL"
        print(f"{verdict} {page}: {name} ({len([l for l in lines if l.strip()])} commands)")
        if result.returncode != 0:
            failures += 1
            print("  " + "\n  ".join((result.stdout + result.stderr).strip().splitlines()[-15:]))
print(f"docs_commands: {len(blocks) - failures} of {len(blocks)} runnable blocks ran")
sys.exit(1 if failures else 0)
