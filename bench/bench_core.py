"""Single-matrix decomposition: ours vs transforms3d and scipy, side by side in one run.

    python bench/bench_core.py [--rounds N] [--ours-python PYTHON]

Prints the median time per matrix (microseconds) of each, on the same
random affine matrices, and the ratios (the median of the per-round ratios;
the three are timed in turn, round by round, so load hits them alike).
Targets, in the Python GDB and LLDB-16 embed (Debian's /usr/bin/python3,
3.11): ours >= 10x faster than transforms3d (decompose44 + mat2euler) and
>= 30x faster than scipy (Rotation.from_matrix + as_euler).

The oracles run in this interpreter, with its numpy, scipy and transforms3d
(their versions are printed: scipy's Rotation is several times slower in
1.17 than in Debian's 1.10).  ``--ours-python`` times ours in a child
process of another interpreter instead (e.g. ``--ours-python
/usr/bin/python3`` from a Python whose oracles come from pip), each round
between the oracles' rounds; the child only times, this process waits.
"""

import argparse
import os
import random
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from matrix_decompose import compose, decompose  # noqa: E402

OURS = "ours (decompose)"
TRANSFORMS3D = "transforms3d (decompose44 + mat2euler)"
SCIPY = "scipy (from_matrix + as_euler)"


def sample_matrices(count, seed=1):
    generator = random.Random(seed)
    matrices = []
    for _ in range(count):
        translation = [generator.uniform(-100, 100) for _ in range(3)]
        rotation = [generator.uniform(-180, 180), generator.uniform(-89, 89),
                    generator.uniform(-180, 180)]
        scale = [generator.uniform(0.1, 10) for _ in range(3)]
        matrices.append(compose(translation, rotation, scale))
    return matrices


def per_call_microseconds(function, inputs, rounds):
    """Median over ``rounds`` of the mean time of one call over all ``inputs``."""
    timings = []
    for _ in range(rounds):
        start = time.perf_counter()
        for item in inputs:
            function(item)
        timings.append((time.perf_counter() - start) / len(inputs) * 1e6)
    return statistics.median(timings)


def serve_ours(count):
    """Child side of ``--ours-python``: one round of ours per line read, its time written."""
    matrices = sample_matrices(count)
    print(sys.version.split()[0], flush=True)
    for _ in sys.stdin:
        print(repr(per_call_microseconds(decompose, matrices, 1)), flush=True)


class OursElsewhere:
    """Ours timed round by round in a child process of ``python``."""

    def __init__(self, python, count):
        self.child = subprocess.Popen([python, os.path.abspath(__file__), "--serve-ours",
                                       "--matrices", str(count)],
                                      stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                      universal_newlines=True)
        self.version = self.child.stdout.readline().strip()

    def round(self):
        self.child.stdin.write("round\n")
        self.child.stdin.flush()
        return float(self.child.stdout.readline())

    def close(self):
        self.child.stdin.close()
        self.child.wait(timeout=60)


def oracles():
    """{name: function of a 4x4 numpy array} and their versions; ({}, reason) without them."""
    try:
        import numpy
        import scipy
        import transforms3d
        from scipy.spatial.transform import Rotation
        from transforms3d.affines import decompose44
        from transforms3d.euler import mat2euler
    except ImportError as error:
        return {}, "oracles missing (%s): scripts/install-deps.sh --test installs them" % error

    def with_transforms3d(matrix):
        translation, rotation, zooms, shears = decompose44(matrix)
        return translation, mat2euler(rotation, "sxyz"), zooms

    def with_scipy(matrix):
        linear = matrix[:3, :3]
        zooms = numpy.linalg.norm(linear, axis=0)
        return matrix[:3, 3], Rotation.from_matrix(linear / zooms).as_euler("xyz"), zooms

    versions = "numpy %s, scipy %s, transforms3d %s" % (numpy.__version__, scipy.__version__,
                                                       transforms3d.__version__)
    return {TRANSFORMS3D: with_transforms3d, SCIPY: with_scipy}, versions


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=31)
    parser.add_argument("--matrices", type=int, default=2000)
    parser.add_argument("--ours-python", metavar="PYTHON",
                        help="time ours in a child process of this interpreter")
    parser.add_argument("--serve-ours", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.serve_ours:
        return serve_ours(args.matrices)
    matrices = sample_matrices(args.matrices)
    if args.ours_python:
        elsewhere = OursElsewhere(args.ours_python, args.matrices)
        ours_version, time_ours = elsewhere.version, elsewhere.round
    else:
        elsewhere = None
        ours_version = sys.version.split()[0]

        def time_ours():
            return per_call_microseconds(decompose, matrices, 1)
    theirs, versions = oracles()
    if theirs:
        import numpy
        # the same matrices as numpy arrays (column-major memory -> rows of M)
        arrays = [numpy.array(m, dtype=float).reshape(4, 4).T.copy() for m in matrices]
    times = {OURS: []}
    times.update((name, []) for name in theirs)
    ratios = {name: [] for name in theirs}
    for _ in range(max(3, args.rounds)):
        ours = time_ours()
        times[OURS].append(ours)
        for name, function in theirs.items():
            microseconds = per_call_microseconds(function, arrays, 1)
            times[name].append(microseconds)
            ratios[name].append(microseconds / ours)
    if elsewhere is not None:
        elsewhere.close()
    print("ours in Python %s; oracles in Python %s (%s); %d matrices, %d rounds, median per "
          "matrix:" % (ours_version, sys.version.split()[0], versions, len(matrices),
                       len(times[OURS])))
    for name, values in times.items():
        ratio = "   ours is %.1fx faster" % statistics.median(ratios[name]) if name in ratios else ""
        print("  %-42s %7.2f us%s" % (name, statistics.median(values), ratio))


if __name__ == "__main__":
    main()
