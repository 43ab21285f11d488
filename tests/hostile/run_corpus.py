#!/usr/bin/python3
"""Hostile-input corpus for the four tools (tests/hostile/run_corpus.py BIN_DIR SOURCE_DIR).

Builds several hundred bad inputs and faults from the shipped cases, reference answer files
and real run directories, runs each against the tool that reads it, and checks the README's
error policy on every one:
  - no crash (a signal or a sanitizer report), no hang (a time limit per run);
  - an exit status the policy names: 0, 2 (bad input), 3 (breakdown), 4 (output), 130;
  - exit 2 prints exactly one line on stderr, starting "TOOL: error:";
  - a refused input leaves every existing file as it was (run directories, -o targets).
Inputs that are still valid (a mutation to another legal value) may be accepted; a generated
run that is accepted is then run for a few steps, which must also follow the policy.
Prints one line per class and every violation; exits 1 if there is any.
"""
import concurrent.futures
import copy
import hashlib
import os
import random
import shutil
import subprocess
import sys
import tempfile
import threading

import yaml

ALLOWED = {0, 2, 3, 4}
TIME_LIMIT = 60  # s per command: a hang is a run past this


class Corpus:
    def __init__(self, bindir, source):
        self.bin = bindir
        self.source = source
        self.work = tempfile.mkdtemp(prefix="intusph-hostile-")
        self.results = {}  # class -> [count, violations]
        self.violations = []
        self.lock = threading.Lock()

    def tool(self, name):
        return os.path.join(self.bin, name)

    def run(self, args, cwd=None):
        try:
            p = subprocess.run(args, cwd=cwd, capture_output=True, text=True, errors="replace",
                               timeout=TIME_LIMIT, env=dict(os.environ, OMP_NUM_THREADS="1"))
            return p.returncode, p.stdout, p.stderr
        except subprocess.TimeoutExpired:
            return "hang", "", ""

    def check(self, klass, label, args, protected=(), accept_zero=True, cwd=None):
        """Runs ARGS; records a violation of the policy. Returns the exit status."""
        before = {path: digest(path) for path in protected}
        status, out, err = self.run(args, cwd)
        problem = None
        tool = os.path.basename(args[0])
        if status == "hang":
            problem = f"hang (over {TIME_LIMIT} s)"
        elif status < 0 or "Sanitizer" in err or "runtime error:" in err:
            problem = f"crash (status {status})"
        elif status not in ALLOWED:
            problem = f"exit status {status}, not one of the policy's"
        elif status == 0 and not accept_zero:
            problem = "accepted (exit 0) where a refusal was expected"
        elif status == 2:
            lines = [line for line in err.splitlines() if line.strip()]
            # "TOOL: error:", or "TOOL SUBCOMMAND: error:" (intusph-post's argparse)
            first = lines[0] if lines else ""
            if len(lines) != 1 or not first.startswith(tool) or ": error:" not in first[:60]:
                problem = f"exit 2 with {len(lines)} stderr lines: {err.strip()[:200]!r}"
        if status != 0 and problem is None:
            changed = [p for p, d in before.items() if digest(p) != d]
            if changed:
                problem = "refused, but changed " + ", ".join(changed)
        self.record(klass, label, problem, args, err or out)
        return status

    def record(self, klass, label, problem, args=(), output=""):
        with self.lock:
            entry = self.results.setdefault(klass, [0, 0])
            entry[0] += 1
            if problem:
                entry[1] += 1
                self.violations.append(f"[{klass}] {label}: {problem}\n    $ {' '.join(args)}\n"
                                       f"    {output.strip()[:300]}")

    # ---- inputs ------------------------------------------------------------------------
    def generate(self, case_file, run_dir):
        subprocess.run([self.tool("intusph-gen"), case_file, "-o", run_dir, "--force"],
                       capture_output=True, check=True)

    def short_run(self, klass, label, run_dir, extra=()):
        return self.check(klass, label, [self.tool("intusph-sph"), run_dir, "--steps", "4",
                                         "--quiet", "--no-vtu", "--threads", "1", *extra])


def digest(path):
    if os.path.isdir(path):
        h = hashlib.sha1()
        for root, dirs, files in sorted(os.walk(path)):
            dirs.sort()
            for name in sorted(files):
                h.update(name.encode())
                h.update(digest(os.path.join(root, name)).encode())
        return "dir:" + h.hexdigest()
    if not os.path.exists(path):
        return "missing"
    with open(path, "rb") as f:
        return hashlib.sha1(f.read()).hexdigest()


BAD_VALUES = ["nan", ".inf", "-.inf", "-1", "0", "1.0e300", "-1.0e-300", "abc", "[]", "{}", "null",
              "2147483648", "'3'"]


def leaves(node, path=()):
    """Paths of every scalar in a YAML tree."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from leaves(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, path + (i,))
    else:
        yield path


def set_at(tree, path, value):
    node = tree
    for k in path[:-1]:
        node = node[k]
    if value is DELETE:
        del node[path[-1]]
    else:
        node[path[-1]] = value


DELETE = object()


def dump(tree, replacement=None):
    text = yaml.safe_dump(tree, sort_keys=False)
    return text if replacement is None else text.replace("__HOSTILE__", replacement)


def case_mutations(c, rng):
    """Every scalar of three shipped cases set to each bad value, or deleted."""
    cases = ["hydrostatic_tank_2d", "static_drop_water_water_2d_dxR025",
             "orifice_bubble_3d_2mm_coarse"]
    jobs = []
    for name in cases:
        path = os.path.join(c.source, "cases", name, "case.yaml")
        tree = yaml.safe_load(open(path))
        tree.pop("description", None)
        paths = list(leaves(tree))
        for leaf in paths:
            for value in rng.sample(BAD_VALUES, 4) + [DELETE]:
                t = copy.deepcopy(tree)
                set_at(t, leaf, "__HOSTILE__" if value is not DELETE else DELETE)
                text = dump(t, None if value is DELETE else value)
                label = f"{name}:{'.'.join(map(str, leaf))}={'<deleted>' if value is DELETE else value}"
                jobs.append((label, text))
    # Structural damage: duplicate keys, truncation, binary junk, an empty file.
    base = open(os.path.join(c.source, "cases", cases[0], "case.yaml")).read()
    jobs.append(("duplicate key", base + "\nspacing: 0.02\n"))
    jobs.append(("empty file", ""))
    jobs.append(("binary junk", "\x00\x01\xff\xfe" * 64))
    for cut in (10, 50, 200, 400, len(base) - 20):
        jobs.append((f"truncated at {cut}", base[:cut]))
    return jobs


def scratch_file(c, name, text):
    """A fresh folder under the corpus's work folder holding NAME with TEXT."""
    d = tempfile.mkdtemp(dir=c.work)
    path = os.path.join(d, name)
    with open(path, "w") as f:
        f.write(text)
    return d, path


def run_case_mutation(c, job):
    label, text = job
    d, case = scratch_file(c, "case.yaml", text)
    run = os.path.join(d, "run")
    os.makedirs(run)
    with open(os.path.join(run, ".intusph-run"), "w") as f:
        f.write("an earlier run\n")
    with open(os.path.join(run, "notes.txt"), "w") as f:
        f.write("the user's notes\n")
    status = c.check("case.yaml", label, [c.tool("intusph-gen"), case, "-o", run],
                     protected=[run])
    if status == 0:
        c.short_run("accepted case, 4 steps", label, run)
    shutil.rmtree(d, ignore_errors=True)


def params_mutations(c, rng, run_dir):
    tree = yaml.safe_load(open(os.path.join(run_dir, "params.yaml")))
    jobs = []
    for leaf in leaves(tree):
        for value in rng.sample(BAD_VALUES, 2):
            t = copy.deepcopy(tree)
            set_at(t, leaf, "__HOSTILE__")
            jobs.append((f"params.yaml:{'.'.join(map(str, leaf))}={value}", dump(t, value)))
    return jobs


def run_params_mutation(c, run_dir, job):
    label, text = job
    d = tempfile.mkdtemp(dir=c.work)
    run = os.path.join(d, "run")
    shutil.copytree(run_dir, run)
    with open(os.path.join(run, "params.yaml"), "w") as f:
        f.write(text)
    c.short_run("params.yaml", label, run)
    shutil.rmtree(d, ignore_errors=True)


def file_faults(c, run_dir):
    """Truncated and byte-flipped particles.vtu and checkpoints, missing files."""
    jobs = []
    vtu = open(os.path.join(run_dir, "particles.vtu"), "rb").read()
    for cut in (0, 10, 100, len(vtu) // 3, len(vtu) - 10):
        jobs.append(("particles.vtu", f"truncated to {cut} bytes", "particles.vtu", vtu[:cut], ()))
    rng = random.Random(14)
    for k in range(25):
        at = rng.randrange(len(vtu))
        flipped = bytearray(vtu)
        flipped[at] ^= 1 << rng.randrange(8)
        jobs.append(("particles.vtu", f"bit flip at byte {at}", "particles.vtu", bytes(flipped), ()))
    # A checkpoint of the same run after a few steps.
    d = tempfile.mkdtemp(dir=c.work)
    shutil.copytree(run_dir, os.path.join(d, "run"))
    subprocess.run([c.tool("intusph-sph"), os.path.join(d, "run"), "--steps", "3", "--quiet",
                    "--no-vtu"], capture_output=True, check=True)
    state = open(os.path.join(d, "run", "checkpoint", "state.bin"), "rb").read()
    for k in range(50):
        at = rng.randrange(len(state))
        flipped = bytearray(state)
        flipped[at] ^= 1 << rng.randrange(8)
        jobs.append(("checkpoint", f"bit flip at byte {at}", "checkpoint/state.bin", bytes(flipped),
                     ("--restart",), d))
    for cut in (0, 3, 8, 60, len(state) // 2, len(state) - 1):
        jobs.append(("checkpoint", f"truncated to {cut} bytes", "checkpoint/state.bin", state[:cut],
                     ("--restart",), d))
    jobs.append(("run directory", "no particles.vtu", "particles.vtu", None, ()))
    jobs.append(("run directory", "no params.yaml", "params.yaml", None, ()))
    jobs.append(("checkpoint", "no checkpoint", "checkpoint/state.bin", None, ("--restart",), d))
    return jobs


def run_file_fault(c, run_dir, job):
    klass, label, name, content, extra = job[:5]
    source = job[5] + "/run" if len(job) > 5 else run_dir
    d = tempfile.mkdtemp(dir=c.work)
    run = os.path.join(d, "run")
    shutil.copytree(source, run)
    target = os.path.join(run, name)
    if content is None:
        if os.path.exists(target):
            os.remove(target)
    else:
        with open(target, "wb") as f:
            f.write(content)
    status = c.short_run(klass, label, run, extra)
    # A damaged input is refused; a flip the format cannot see (in a float's last bits of
    # particles.vtu) may run, but a corrupt checkpoint never restarts.
    if klass == "checkpoint" and status == 0:
        c.record(klass + " (accepted?)", label, "a corrupt checkpoint was accepted")
    shutil.rmtree(d, ignore_errors=True)


def option_jobs(c):
    """Every number option of every tool given each bad value."""
    values = ["nan", "inf", "-inf", "-1", "0", "1e308", "abc", ""]
    sph = [c.tool("intusph-sph"), "RUN"]
    analytic = c.tool("intusph-analytic")
    options = {
        "intusph-sph": [(sph, o) for o in ("--threads", "--end", "--steps", "--checkpoint-every",
                                           "--diagnostics-every", "--clock")],
        "intusph-gen": [([c.tool("intusph-gen"), "CASE", "-o", "OUT"], o)
                        for o in ("--max-particles", "--format")],
    }
    analytic_options = {
        "patel": ["--R0", "--Pg0", "--eta", "--sigma", "--supply-mass", "--supply-time",
                  "--supply-start", "--gas-sound-speed", "--gas-rho0", "--gas-mass", "--Pa",
                  "--dimension", "--gas-temperature", "--molar-mass", "--cells", "--end", "--every"],
        "fire": ["--end", "--every"],
        "steel": ["--section-factor", "--dft", "--lambda", "--coating-density",
                  "--coating-specific-heat", "--dt", "--end", "--limit", "--viscosity-scale"],
        "conductivity": ["--T-end", "--rates", "--viscosity-scale"],
        "cell": ["--R0", "--S0", "--Pg0", "--eta", "--sigma", "--end", "--every"],
        "expansion": ["--cone", "--heating-rate", "--steel", "--dft", "--end", "--T-end"],
        "insensitivity": ["--bubbles"],
        "parametric": ["--section-factors", "--dfts", "--limit"],
        "calibrate": ["--lo", "--hi"],
    }
    jobs = []
    for tool, entries in options.items():
        for prefix, option in entries:
            for v in values:
                jobs.append((tool, prefix, option, v))
    for sub, opts in analytic_options.items():
        for option in opts:
            for v in values:
                jobs.append(("intusph-analytic " + sub, [analytic, sub], option, v))
    return jobs


def run_option(c, run_dir, case_file, job):
    klass, prefix, option, value = job
    args = [run_dir if a == "RUN" else case_file if a == "CASE" else a for a in prefix]
    d = tempfile.mkdtemp(dir=c.work)
    args = [os.path.join(d, "out") if a == "OUT" else a for a in args]
    extra = []
    if "expansion" in klass:
        extra = ["--specimen", "B08ISO"] if option not in ("--cone", "--heating-rate") else []
    if "calibrate" in klass:
        extra = ["--train", "B08ISO"]
    if "intusph-sph" in klass:
        # a copy, so the options cannot change the shared run
        shutil.copytree(run_dir, os.path.join(d, "run"))
        args[1] = os.path.join(d, "run")
        extra = ["--quiet", "--no-vtu"] + (["--steps", "2"] if option != "--steps" else [])
    c.check(klass + " options", f"{option} {value!r}", args + extra + [option, value])
    shutil.rmtree(d, ignore_errors=True)


def answer_jobs(c, rng):
    """Each number of three reference answer files replaced by a bad one."""
    matrix = os.path.join(c.source, "tests", "reference", "sphysics2d-matrix")
    cells = sorted(x for x in os.listdir(matrix) if x.startswith("c"))[:3]
    jobs = []
    for cell in cells:
        lines = open(os.path.join(matrix, cell, "answers.txt")).read().splitlines()
        for i, line in enumerate(lines):
            tokens = line.split()
            if not tokens:
                continue
            for bad in rng.sample(["nan", "-1", "0", "1e30", "x", "9999999999", "-0.5"], 2):
                changed = lines.copy()
                changed[i] = " ".join([bad] + tokens[1:])
                jobs.append((f"{cell}:{i + 1}={bad}", "\n".join(changed) + "\n"))
        jobs.append((f"{cell}: truncated", "\n".join(lines[: len(lines) // 2]) + "\n"))
    return jobs


def run_answer(c, job):
    label, text = job
    d, answers = scratch_file(c, "answers.txt", text)
    status = c.check("answer files", label, [c.tool("intusph-gen"), "--from-sphysics", answers,
                                              "-o", os.path.join(d, "run")])
    if status == 0:
        c.short_run("accepted answer file, 4 steps", label, os.path.join(d, "run"))
    shutil.rmtree(d, ignore_errors=True)


def output_jobs(c, case_file):
    """-o at things that must not be replaced."""
    jobs = []
    for kind in ("existing file", "folder of other runs", "the case's own folder", "read-only folder"):
        jobs.append(("intusph-gen -o", kind))
    for sub in ("patel", "fire iso834", "steel"):
        for kind in ("existing folder", "missing folder", "read-only folder", "a full device"):
            jobs.append(("intusph-analytic -o", sub + ": " + kind))
    return jobs


def run_output(c, case_file, job):
    klass, label = job
    d = tempfile.mkdtemp(dir=c.work)
    other = os.path.join(d, "runs")
    os.makedirs(os.path.join(other, "a"))
    with open(os.path.join(other, "a", "result.csv"), "w") as f:
        f.write("1,2,3\n")
    readonly = os.path.join(d, "ro")
    os.makedirs(readonly)
    os.chmod(readonly, 0o555)
    case_dir = os.path.join(d, "case")
    os.makedirs(case_dir)
    shutil.copy(case_file, os.path.join(case_dir, "case.yaml"))
    existing = os.path.join(d, "existing.txt")
    with open(existing, "w") as f:
        f.write("keep me\n")
    protected = [other, case_dir, existing]
    if klass == "intusph-gen -o":
        target = {"existing file": existing, "folder of other runs": other,
                  "the case's own folder": case_dir, "read-only folder": readonly + "/run"}[label]
        case = os.path.join(case_dir, "case.yaml")
        # As root a read-only folder is writable: then the run may be written.
        c.check(klass, label, [c.tool("intusph-gen"), case, "-o", target], protected,
                accept_zero=label == "read-only folder")
    else:
        sub, kind = label.split(": ")
        target = {"existing folder": other, "missing folder": d + "/none/out.csv",
                  "read-only folder": readonly + "/out.csv", "a full device": "/dev/full"}[kind]
        c.check(klass, label, [c.tool("intusph-analytic"), *sub.split(), "-o", target], protected,
                accept_zero=kind == "read-only folder")
        if kind == "a full device" and not os.path.exists("/dev/full"):
            c.record(klass, label, "/dev/full was replaced")
    os.chmod(readonly, 0o755)
    shutil.rmtree(d, ignore_errors=True)


def input_jobs(c):
    """Every kind of file a tool should refuse to read, in every slot that names a file
    (issue 32): a device that never ends, a FIFO nobody writes (an open() that blocks), a
    folder, a 65 MiB table, and for the specimen table's steel records a path out of its
    folder; and standard output on a full disk."""
    slots = [("intusph-gen CASE", ["intusph-gen", "X", "-o", "OUT"]),
             ("intusph-gen --from-sphysics", ["intusph-gen", "--from-sphysics", "X", "-o", "OUT"]),
             ("intusph-analytic --steel-history", ["intusph-analytic", "expansion", "--fire", "iso834",
                                                   "--steel-history", "X"]),
             ("intusph-analytic --fire FILE", ["intusph-analytic", "steel", "--fire", "X"]),
             ("intusph-analytic --viscosity", ["intusph-analytic", "expansion", "--specimen", "B08ISO",
                                               "--viscosity", "X"]),
             ("intusph-sph particles.vtu", ["intusph-sph", "RUN", "--steps", "2", "--quiet"])]
    kinds = ["/dev/zero", "a FIFO", "a folder", "65 MiB"]
    jobs = [(slot, args, kind) for slot, args in slots for kind in kinds]
    jobs += [("specimens.csv steel_history", None, kind) for kind in ("../", "/etc/passwd", "a symlink out")]
    jobs += [("standard output", ["intusph-analytic", "fire", "iso834"], "/dev/full"),
             ("standard output", ["intusph-gen", "--list-keys"], "/dev/full")]
    return jobs


def run_input(c, run_dir, job):
    slot, args, kind = job
    d = tempfile.mkdtemp(dir=c.work)
    if slot == "standard output":
        with open("/dev/full", "w") as full:
            p = subprocess.run([c.tool(args[0]), *args[1:]], stdout=full, stderr=subprocess.PIPE, text=True,
                               timeout=TIME_LIMIT)
        lines = [line for line in p.stderr.splitlines() if line.strip()]
        ok = p.returncode == 4 and len(lines) == 1 and "standard output: write failed" in lines[0]
        c.record("input files", f"{' '.join(args)} > /dev/full", None if ok else
                 f"exit {p.returncode} with {p.stderr.strip()[:200]!r}", args, p.stderr)
    elif slot == "specimens.csv steel_history":
        tables = os.path.join(d, "tables")
        os.makedirs(tables)
        os.makedirs(os.path.join(d, "outside"))
        with open(os.path.join(d, "outside", "record.csv"), "w") as f:
            f.write("root:x:0:0\n")
        os.symlink(os.path.join(d, "outside"), os.path.join(tables, "link"))
        cell = {"../": "../outside/record.csv", "/etc/passwd": "/etc/passwd", "a symlink out": "link/record.csv"}[kind]
        with open(os.path.join(tables, "specimens.csv"), "w") as f:
            f.write("id,heating,steel_mm,dft_mm,measured_E,zhang_E,thesis_E,steel_history\n"
                    f"B08ISO,iso834,10,0.8670,23.0,25.7,28.47,{cell}\n")
        args = [c.tool("intusph-analytic"), "expansion", "--specimen", "B08ISO", "--specimens",
                os.path.join(tables, "specimens.csv")]
        status = c.check("input files", f"{slot}: {kind}", args, accept_zero=False)
        if status == 2 and "root:" in c.run(args)[2]:
            c.record("input files", f"{slot}: {kind} (quoted the file)", "quoted a line of the file outside")
    else:
        target = os.path.join(d, "input")
        if kind == "/dev/zero":
            target = "/dev/zero"
        elif kind == "a FIFO":
            os.mkfifo(target)
        elif kind == "a folder":
            os.makedirs(target)
        else:
            with open(target, "w") as f:
                f.write("temperature_C,viscosity_Pa_s\n")
            os.truncate(target, 65 << 20)
        run = os.path.join(d, "run")
        if args[1] == "RUN":
            shutil.copytree(run_dir, run)
            particles = os.path.join(run, "particles.vtu")
            os.remove(particles)
            if kind == "/dev/zero":
                os.symlink("/dev/zero", particles)
            else:
                os.rename(target, particles)
        words = [c.tool(args[0])] + [target if a == "X" else os.path.join(d, "out") if a == "OUT" else
                                     run if a == "RUN" else a for a in args[1:]]
        c.check("input files", f"{slot}: {kind}", words, accept_zero=False)
    shutil.rmtree(d, ignore_errors=True)


def post_jobs(c):
    return [["compare-sphysics"], ["laplace", "NOWHERE", "--sigma", "1"],
            ["laplace", "RUN", "--sigma", "1", "--plane", "q"],
            ["profile", "RUN", "--field", "nonsense"], ["slice", "RUN", "--plane", "xz=abc"],
            ["radius", "RUN"], ["decay", "RUN"], ["front", "RUN"], ["analytic", "NOWHERE.csv"],
            ["film", "RUN"], ["orifice", "RUN"], ["laplace", "RUN", "--sigma", "1", "--radius", "nan"],
            ["laplace", "RUN", "--sigma", "1", "--radius", "-1"],
            ["laplace", "RUN", "--sigma", "nan"], ["compare-sphysics", "RUN", "NOWHERE"],
            ["slice", "NOWHERE"], ["profile", "RUN", "--from", "0,0", "--to", "x,1"]]


def run_post(c, run_dir, args):
    post = os.path.join(c.bin, "intusph-post")
    args = [run_dir if a == "RUN" else a for a in args]
    c.check("intusph-post", " ".join(args), [post, *args])


def main():
    bindir, source = sys.argv[1], sys.argv[2]
    c = Corpus(bindir, source)
    rng = random.Random(2026)
    base_case = os.path.join(source, "cases", "static_drop_water_water_2d_dxR025", "case.yaml")
    run_dir = os.path.join(c.work, "base-run")
    c.generate(base_case, run_dir)
    tasks = []
    tasks += [(run_case_mutation, (c, j)) for j in case_mutations(c, rng)]
    tasks += [(run_params_mutation, (c, run_dir, j)) for j in params_mutations(c, rng, run_dir)]
    tasks += [(run_file_fault, (c, run_dir, j)) for j in file_faults(c, run_dir)]
    tasks += [(run_option, (c, run_dir, base_case, j)) for j in option_jobs(c)]
    tasks += [(run_answer, (c, j)) for j in answer_jobs(c, rng)]
    tasks += [(run_output, (c, base_case, j)) for j in output_jobs(c, base_case)]
    tasks += [(run_post, (c, run_dir, j)) for j in post_jobs(c)]
    tasks += [(run_input, (c, run_dir, j)) for j in input_jobs(c)]
    workers = int(os.environ.get("HOSTILE_JOBS", os.cpu_count() or 2))
    with concurrent.futures.ThreadPoolExecutor(workers) as pool:
        for future in [pool.submit(f, *a) for f, a in tasks]:
            future.result()
    total = sum(n for n, _ in c.results.values())
    print(f"hostile corpus: {total} runs, {len(c.violations)} violations of the error policy")
    for klass, (n, bad) in sorted(c.results.items()):
        print(f"  {klass:38s} {n:5d} runs  {bad:3d} violations")
    for v in c.violations:
        print(v)
    shutil.rmtree(c.work, ignore_errors=True)
    return 1 if c.violations else 0


if __name__ == "__main__":
    sys.exit(main())
