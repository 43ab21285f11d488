#!/usr/bin/env python3
"""compare_runs.py RUN_A RUN_B: the last snapshots of two runs (a .vtu or a distributed
run's .pvtu), rows matched by particle id. Prints the largest difference of each field and
the position difference, and exits 1 unless every field is bit-for-bit the same."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "postprocess"))
from intusph_post.runs import read_vtu, snapshots  # noqa: E402


def main(a, b):
    (time_a, file_a), (time_b, file_b) = snapshots(a)[-1], snapshots(b)[-1]
    if len(snapshots(a)) != len(snapshots(b)):
        print(f"snapshot counts differ: {len(snapshots(a))} and {len(snapshots(b))}")
        return 1
    if time_a != time_b:
        print(f"last snapshot times differ: {time_a!r} and {time_b!r}")
        return 1
    A, B = read_vtu(file_a), read_vtu(file_b)
    if len(A["x"]) != len(B["x"]):
        print(f"particle counts differ: {len(A['x'])} and {len(B['x'])}")
        return 1
    same = True
    for name in A:
        identical = np.array_equal(A[name], B[name])
        same = same and identical
        diff = np.abs(A[name].astype(float) - B[name].astype(float)).max() if len(A[name]) else 0.0
        print(f"  {name}: {'identical' if identical else f'largest difference {diff:.3e}'}")
    print(f"  t = {time_a:.9g} s, {len(A['x'])} particles: {'bit-identical' if same else 'DIFFERENT'}")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
