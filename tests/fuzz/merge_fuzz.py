"""The PVTU/merge fuzzer: `intusph-post merge` on damaged copies of a distributed run.

usage: merge_fuzz.py SEED_RUN SECONDS [--seed N] [--max-runs N] [--findings DIR] [--work DIR]

SEED_RUN is a run written on 2 or more ranks (output/PART_nnnn.pvtu over output/pieces/).
Each execution copies it, damages one to three of its files (bit flips, truncation, random
bytes inserted, overwritten or deleted, a number in an XML header replaced by an extreme one;
a piece copied from another snapshot, deleted, or replaced by a link to a device; a Piece
left out of or added to a .pvtu, or pointed outside its folder; a damaged particles.pvd) and
runs the merge in a child process, as the tool runs (cli.main, its stdout and stderr to
files, 20 s at most). A finding is anything outside the error policy:
  - a signal (a crash in VTK: SIGSEGV, SIGABRT, SIGFPE) or 20 s without an answer (a hang);
  - an exit status other than 0, 2 (bad input) or 4 (an output it cannot write);
  - on a refusal, more than one line on stderr, or one not in the tool's own words (a
    traceback, VTK's log), or anything written: output/ must list the same files, and
    particles.pvd must be unchanged;
  - on success, a merged snapshot that does not hold every particle of its pieces, in id
    order, or a temporary file left behind.
Each finding is kept under --findings (the damaged run, the child's stderr, what was done).
Prints the executions, the outcomes and the findings; exits 1 if there were findings.
The mutations come from a seeded generator: the same seed and code give the same inputs.
"""
import argparse
import os
import random
import re
import shutil
import signal
import sys
import time
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "postprocess"))

from intusph_post import cli  # noqa: E402  (imports vtk, silenced as the tool silences it)

INTERESTING = [b"0", b"-1", b"1", b"2147483647", b"2147483648", b"4294967295", b"4294967296",
               b"9223372036854775807", b"18446744073709551615", b"1e308", b"1e400", b"nan", b"inf",
               b"-inf", b"", b"x", b"00000000000000000000001", b"3.5", b"-2147483648"]


def files_of(run):
    out = os.path.join(run, "output")
    pvtus = sorted(os.path.join(out, f) for f in os.listdir(out) if f.endswith(".pvtu"))
    pieces = sorted(os.path.join(out, "pieces", f) for f in os.listdir(os.path.join(out, "pieces")))
    regular = [f for f in pvtus + pieces if os.path.isfile(f) and not os.path.islink(f)]
    return ([f for f in pvtus if f in regular], [f for f in pieces if f in regular],
            os.path.join(out, "particles.pvd"))


def byte_mutation(rng, data):
    kind = rng.randrange(6)
    if not data:
        return bytes(rng.randrange(256) for _ in range(rng.randrange(1, 64))), "random bytes into an empty file"
    at = rng.randrange(len(data))
    if kind == 0:
        b = bytearray(data)
        k = rng.randint(1, 8)
        for _ in range(k):
            i = rng.randrange(len(b))
            b[i] ^= 1 << rng.randrange(8)
        return bytes(b), f"{k} bits flipped"
    if kind == 1:
        return data[:at], f"truncated to {at} bytes"
    if kind == 2:
        n = rng.randint(1, 32)
        return data[:at] + bytes(rng.randrange(256) for _ in range(n)) + data[at + n:], f"{n} bytes overwritten at {at}"
    if kind == 3:
        n = rng.randint(1, 64)
        return data[:at] + bytes(rng.randrange(256) for _ in range(n)) + data[at:], f"{n} bytes inserted at {at}"
    if kind == 4:
        n = rng.randint(1, 256)
        return data[:at] + data[at + n:], f"{n} bytes deleted at {at}"
    # A number in the XML head (before the appended data) replaced by an extreme value.
    head = data.find(b"<AppendedData")
    head = len(data) if head < 0 else head
    numbers = [m for m in re.finditer(rb"-?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?", data[:head])]
    if not numbers:
        return data[:at], f"truncated to {at} bytes"
    m = rng.choice(numbers)
    value = rng.choice(INTERESTING)
    return data[:m.start()] + value + data[m.end():], f"number {m.group(0)[:20]!r} at {m.start()} -> {value!r}"


def structural_mutation(rng, run):
    pvtus, pieces, pvd = files_of(run)
    kind = rng.randrange(9)
    if kind == 0 and len(pieces) > 2:  # a piece of another snapshot under this one's name
        a, b = rng.sample(pieces, 2)
        shutil.copyfile(a, b)
        return f"{os.path.basename(a)} copied over {os.path.basename(b)}"
    if kind == 1 and pieces:
        victim = rng.choice(pieces)
        os.remove(victim)
        return f"{os.path.basename(victim)} deleted"
    if kind == 2 and pieces:
        victim = rng.choice(pieces)
        os.remove(victim)
        os.symlink(rng.choice(["/dev/zero", "/dev/null", "/etc/passwd", "/nonexistent"]), victim)
        return f"{os.path.basename(victim)} a link to {os.readlink(victim)}"
    if kind in (3, 4, 5) and pvtus:
        target = rng.choice(pvtus)
        text = open(target, "rb").read()
        lines = text.split(b"\n")
        at = [i for i, line in enumerate(lines) if b"<Piece " in line]
        if not at:
            return "no Piece line to change"
        i = rng.choice(at)
        if kind == 3:
            del lines[i]
            what = "a Piece left out"
        elif kind == 4:
            lines.insert(i, lines[i])
            what = "a Piece listed twice"
        else:
            source = rng.choice([b"../../params.yaml", b"/etc/passwd", b"/dev/zero", b"pieces", b"", b"missing.vtu",
                                 b"pieces/../../case.yaml", b"pieces/../PART_0000.pvtu"])
            lines[i] = re.sub(rb'Source="[^"]*"', b'Source="' + source + b'"', lines[i])
            what = f"a Piece's Source set to {source!r}"
        open(target, "wb").write(b"\n".join(lines))
        return f"{os.path.basename(target)}: {what}"
    if kind == 6:
        text = open(pvd, "rb").read()
        value = rng.choice([b"nan", b"inf", b"-1", b"1e400", b"", b"x"])
        text = re.sub(rb'timestep="[^"]*"', b'timestep="' + value + b'"', text, count=1)
        open(pvd, "wb").write(text)
        return f"particles.pvd: a timestep set to {value!r}"
    if kind == 7:
        text = open(pvd, "rb").read()
        name = rng.choice([b"../params.yaml", b"/dev/zero", b"pieces", b"missing.pvtu", b"pieces/PART_0000_r0000.vtu"])
        text = re.sub(rb'file="[^"]*"', b'file="' + name + b'"', text, count=1)
        open(pvd, "wb").write(text)
        return f"particles.pvd: a file set to {name!r}"
    targets = pvtus + pieces + [pvd]
    target = rng.choice(targets)
    data, what = byte_mutation(rng, open(target, "rb").read())
    open(target, "wb").write(data)
    return f"{os.path.basename(target)}: {what}"


def mutate(rng, run):
    done = []
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        if rng.random() < 0.7:
            pvtus, pieces, pvd = files_of(run)
            target = rng.choice(pvtus + pieces + pieces + [pvd])
            if os.path.islink(target) or not os.path.isfile(target):
                continue
            data, what = byte_mutation(rng, open(target, "rb").read())
            open(target, "wb").write(data)
            done.append(f"{os.path.basename(target)}: {what}")
        else:
            try:
                done.append(structural_mutation(rng, run))
            except OSError as e:  # a file an earlier mutation removed
                done.append(f"skipped ({e.strerror})")
    return done


def listing(run):
    out = os.path.join(run, "output")
    pvd = os.path.join(out, "particles.pvd")
    return sorted(os.listdir(out)), open(pvd, "rb").read() if os.path.isfile(pvd) else None


def run_child(run, work):
    """cli.main(['merge', run]) in a child; returns (how it ended, status, stderr)."""
    err = os.path.join(work, "stderr")
    pid = os.fork()
    if pid == 0:
        try:
            signal.alarm(20)
            fd = os.open(err, os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
            null = os.open(os.devnull, os.O_WRONLY)
            os.dup2(null, 1)
            os.dup2(fd, 2)
            sys.stderr = os.fdopen(2, "w", buffering=1)
            status = cli.main(["merge", run])
            sys.stderr.flush()
            os._exit(status if isinstance(status, int) else 0)
        except SystemExit as e:
            os._exit(e.code if isinstance(e.code, int) else 1)
        except BaseException:
            os._exit(99)
    _, status = os.waitpid(pid, 0)
    text = open(err, "rb").read().decode("utf-8", "replace")
    if os.WIFSIGNALED(status):
        sig = os.WTERMSIG(status)
        return ("hang" if sig == signal.SIGALRM else f"signal {signal.Signals(sig).name}"), None, text
    return "exit", os.WEXITSTATUS(status), text


def check_success(run):
    """A successful merge: every snapshot holds its pieces' particles, in id order."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    out = os.path.join(run, "output")
    problems = []
    if any(f.endswith(".part") for f in os.listdir(out)):
        problems.append("a temporary .part file left behind")
    entries = [(d.get("file"), d.get("timestep")) for d in ET.parse(os.path.join(out, "particles.pvd")).getroot().iter("DataSet")]
    for name, _ in entries:
        if not name.endswith(".vtu"):
            problems.append(f"particles.pvd still lists {name}")
            continue
        pvtu = os.path.join(out, name[:-4] + ".pvtu")
        if not os.path.isfile(pvtu):
            continue
        expected = 0
        for p in ET.parse(pvtu).getroot().iter("Piece"):
            r = vtk.vtkXMLUnstructuredGridReader()
            r.SetFileName(os.path.join(out, p.get("Source")))
            r.Update()
            expected += r.GetOutput().GetNumberOfPoints()
        r = vtk.vtkXMLUnstructuredGridReader()
        r.SetFileName(os.path.join(out, name))
        r.Update()
        grid = r.GetOutput()
        if grid.GetNumberOfPoints() != expected:
            problems.append(f"{name}: {grid.GetNumberOfPoints()} particles, its pieces hold {expected}")
        ids = grid.GetPointData().GetArray("id")
        if ids is not None:
            ids = vtk_to_numpy(ids)
            if len(ids) > 1 and (ids[1:] < ids[:-1]).any():
                problems.append(f"{name}: rows not in id order")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("seed_run")
    ap.add_argument("seconds", type=float)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--max-runs", type=int, default=0, help="stop after N executions (0: none)")
    ap.add_argument("--findings", default="build-fuzz/findings/merge")
    ap.add_argument("--work", default=None)
    a = ap.parse_args()
    if not os.path.isfile(os.path.join(a.seed_run, "output", "particles.pvd")) or not any(
            f.endswith(".pvtu") for f in os.listdir(os.path.join(a.seed_run, "output"))):
        sys.exit(f"merge_fuzz: {a.seed_run}: not a run written on ranks (no output/*.pvtu)")
    rng = random.Random(a.seed)
    work = a.work or os.path.join(os.path.dirname(os.path.abspath(a.findings)), "..", "merge-work")
    os.makedirs(work, exist_ok=True)
    run = os.path.join(work, "run")
    start = time.monotonic()
    executions, findings, outcomes = 0, 0, {}
    while time.monotonic() - start < a.seconds and not (a.max_runs and executions >= a.max_runs):
        if os.path.lexists(run):
            shutil.rmtree(run)
        shutil.copytree(a.seed_run, run, symlinks=True, ignore=shutil.ignore_patterns(".intusph-lock"))
        done = mutate(rng, run)
        before = listing(run)
        how, status, err = run_child(run, work)
        executions += 1
        lines = [line for line in err.splitlines() if line.strip()]
        problems = []
        if how != "exit":
            problems.append(how)
        elif status not in (0, 2, 4):
            problems.append(f"exit {status}")
        elif status == 0:
            if lines:
                problems.append("exit 0 with text on stderr")
            problems += check_success(run)
        else:
            if len(lines) != 1 or not lines[0].startswith("intusph-post: error: "):
                problems.append(f"{len(lines)} stderr lines, not one of the tool's own")
            if listing(run) != before:
                problems.append("a refusal that changed output/")
        key = "ok" if how == "exit" and status == 0 else (f"refused ({status})" if how == "exit" else how)
        outcomes[key] = outcomes.get(key, 0) + 1
        if problems:
            findings += 1
            keep = os.path.join(a.findings, f"{findings:03d}")
            if os.path.lexists(keep):
                shutil.rmtree(keep)
            shutil.copytree(run, os.path.join(keep, "run"), symlinks=True)
            with open(os.path.join(keep, "what.txt"), "w") as f:
                f.write("mutations: " + "; ".join(done) + "\nproblems: " + "; ".join(problems) + "\nstderr:\n" + err)
            print(f"finding {findings}: {'; '.join(problems)} after {'; '.join(done)} ({err.strip()[:200]})")
    elapsed = time.monotonic() - start
    print(f"merge {executions:10d} executions in {elapsed:.0f}s, {findings} findings "
          f"({', '.join(f'{k} {v}' for k, v in sorted(outcomes.items()))})")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
