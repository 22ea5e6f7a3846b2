"""10^5 random inputs to the decomposer: no exception, and an affine result either recomposes
to its matrix within 1e-9 (relative to the largest entry) or carries a flag that says it may
not (gimbal-lock, a warning) or is no plain affine result (degenerate, projective, non-finite).

Magnitudes reach MAGNITUDE_BOUND, 1e300: columns are scaled before products, so the
determinant's sign and the scale survive entries far beyond the cube root of the float range.
"""

import math
import random
import struct

from fuzzing import scaled, seed

from matrix_decompose.decomposition import compose, decompose
from matrix_decompose.euler import CONVENTIONS

MAGNITUDE_BOUND = 1e300
CASES = 100000
ORDERS = sorted(CONVENTIONS)
SPECIALS = (0.0, -0.0, float("nan"), float("inf"), -float("inf"), 5e-324, -5e-324, 1e-310)


def _bounded(value, generator):
    if math.isfinite(value) and abs(value) > MAGNITUDE_BOUND:
        return math.copysign(MAGNITUDE_BOUND * generator.random(), value)
    return value


def _float32(value):
    try:
        return struct.unpack("<f", struct.pack("<f", value))[0]
    except OverflowError:
        return math.copysign(float("inf"), value)


def random_input(generator):
    """(16 numbers in column-major memory order, dtype): one of several families of input."""
    mode = generator.randrange(6)
    if mode == 0:  # any bit pattern
        values = [struct.unpack("<d", generator.getrandbits(64).to_bytes(8, "little"))[0]
                  for _ in range(16)]
    elif mode == 1:  # any magnitude, no structure
        values = [generator.uniform(-1, 1) * 10 ** generator.uniform(-300, 300)
                  for _ in range(16)]
    else:  # affine: bottom row (0, 0, 0, 1), entries of one random magnitude
        magnitude = 10 ** (generator.uniform(-150, 150) if mode == 2 else generator.uniform(-3, 3))
        entries = [generator.uniform(-1, 1) * magnitude for _ in range(12)]
        values = entries[0:3] + [0.0] + entries[3:6] + [0.0] + entries[6:9] + [0.0] + \
            entries[9:12] + [1.0]
        if mode == 4:
            values[generator.randrange(16)] = generator.choice(SPECIALS)
        elif mode == 5:  # a column scaled to (almost) nothing: degenerate or nearly
            column = generator.randrange(3)
            factor = generator.choice((0.0, 1e-12, 1e-300))
            for row in range(3):
                values[column * 4 + row] *= factor
    values = [_bounded(value, generator) for value in values]
    if generator.random() < 0.25:
        return [_float32(value) for value in values], "float32"
    return values, "float64"


def _flagged(result):
    return result.kind != "affine" or result.gimbal_lock or bool(result.warnings)


def test_random_inputs_never_raise_and_affine_results_recompose():
    generator = random.Random(seed())
    problems = []
    for case in range(scaled(CASES)):
        values, dtype = random_input(generator)
        order = generator.choice(ORDERS)
        try:
            result = decompose(values, order=order, dtype=dtype)
            result.summary()
        except Exception as error:  # noqa: BLE001 -- any exception is the finding
            problems.append((case, values, dtype, order, "raised %r" % error))
            continue
        if _flagged(result):
            continue
        back = compose(result.translation, result.rotation, result.scale, order, result.shear)
        if result.projection is not None and result.projection["type"] == "homogeneous":
            back = [value * result.projection["w"] for value in back]  # the parts are M / w
        largest = max(abs(value) for value in values)
        error = max(abs(a - b) for a, b in zip(back, values))
        if not error <= 1e-9 * largest:
            problems.append((case, values, dtype, order,
                             "recomposes with relative error %.3g: %s" % (error / largest,
                                                                          result.summary())))
    assert not problems, "seed %d: %d problems, first: %r" % (seed(), len(problems), problems[0])
