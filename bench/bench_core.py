"""Single-matrix decomposition: ours vs transforms3d and scipy, side by side in one run.

    python bench/bench_core.py [--rounds N]

Prints the median time per matrix (microseconds) of each, on the same
random affine matrices, and the ratios.  Targets (CPython 3.11): ours
<= 3 us, >= 7x faster than transforms3d (decompose44 + mat2euler), >= 20x
faster than scipy (Rotation.from_matrix + as_euler).
"""

import argparse
import os
import random
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from matrix_decompose import compose, decompose  # noqa: E402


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


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=31)
    parser.add_argument("--matrices", type=int, default=2000)
    args = parser.parse_args()
    matrices = sample_matrices(args.matrices)
    results = {"ours (decompose)": per_call_microseconds(decompose, matrices, args.rounds)}
    try:
        import numpy
        from scipy.spatial.transform import Rotation
        from transforms3d.affines import decompose44
        from transforms3d.euler import mat2euler
    except ImportError as error:
        print("oracles missing (%s): pip install numpy scipy transforms3d" % error)
        numpy = None
    if numpy is not None:
        # the same matrices as numpy arrays (column-major memory -> rows of M)
        arrays = [numpy.array(m, dtype=float).reshape(4, 4).T.copy() for m in matrices]

        def with_transforms3d(matrix):
            translation, rotation, zooms, shears = decompose44(matrix)
            return translation, mat2euler(rotation, "sxyz"), zooms

        def with_scipy(matrix):
            linear = matrix[:3, :3]
            zooms = numpy.linalg.norm(linear, axis=0)
            return matrix[:3, 3], Rotation.from_matrix(linear / zooms).as_euler("xyz"), zooms

        # interleave the three, round by round, so machine load hits them alike;
        # each ratio is the median of the per-round ratios
        rounds = max(3, args.rounds)
        times = {"ours (decompose)": [], "transforms3d (decompose44 + mat2euler)": [],
                 "scipy (from_matrix + as_euler)": []}
        ratios = {name: [] for name in times}
        for _ in range(rounds):
            ours = per_call_microseconds(decompose, matrices, 1)
            theirs = {"transforms3d (decompose44 + mat2euler)":
                      per_call_microseconds(with_transforms3d, arrays, 1),
                      "scipy (from_matrix + as_euler)": per_call_microseconds(with_scipy, arrays, 1)}
            times["ours (decompose)"].append(ours)
            for name, microseconds in theirs.items():
                times[name].append(microseconds)
                ratios[name].append(microseconds / ours)
        results = {name: statistics.median(values) for name, values in times.items()}
        ratio_of = {name: statistics.median(values) for name, values in ratios.items() if values}
    else:
        ratio_of = {}
    print("Python %s, %d matrices, median per matrix:" % (sys.version.split()[0], len(matrices)))
    for name, microseconds in results.items():
        ratio = "   ours is %.1fx faster" % ratio_of[name] if name in ratio_of else ""
        print("  %-42s %7.2f us%s" % (name, microseconds, ratio))


if __name__ == "__main__":
    main()
