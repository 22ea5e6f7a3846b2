"""The core under the debuggers' own Python, without numpy, pytest or site-packages.

    /usr/bin/python3 -I -S tests/core/smoke_no_numpy.py

Debian's GDB embeds /usr/bin/python3 (3.11, no numpy).  This script puts only the
repository and this folder on sys.path, proves numpy cannot be imported, then checks
known results built independently by builders.py.  Prints "ok N checks" and exits 0,
or raises AssertionError.
"""

import contextlib
import io
import json
import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.dirname(os.path.dirname(HERE)), HERE]

from builders import (affine, column_major, euler_rotation, glm_perspective,  # noqa: E402
                      max_difference, relative_difference, rotation_about, row_major,
                      rows_from_column_major)
import matrix_decompose  # noqa: E402
from matrix_decompose import CONVENTIONS, compose, decompose  # noqa: E402
from matrix_decompose.cli import main  # noqa: E402

CHECKS = []


def check(name):
    def register(function):
        CHECKS.append((name, function))
        return function
    return register


@check("numpy is not importable here, and the core did not need it")
def _():
    try:
        import numpy  # noqa: F401
    except ImportError:
        pass
    else:
        raise AssertionError("numpy imported: this run does not prove anything")
    assert "numpy" not in sys.modules
    assert matrix_decompose.__file__.startswith(os.path.dirname(os.path.dirname(HERE)))


@check("translation per layout")
def _():
    rows = affine((1.0, 2.0, 3.0), rotation_about("z", 30.0), (2.0, 3.0, 4.0))
    text = "T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4)"
    assert decompose(column_major(rows)).summary() == text
    assert decompose(row_major(rows), layout="row-major").summary() == text


@check("glm::scale(1, 1, -1) reads S=(1, 1, -1), no rotation")
def _():
    result = decompose(column_major(affine(scale=(1.0, 1.0, -1.0))))
    assert result.summary() == "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, -1) mirrored"


@check("gimbal lock in all 24 conventions, first angle pinned")
def _():
    for order in CONVENTIONS:
        proper = order[0].lower() == order[2].lower()
        for pole in ((0.0, 180.0) if proper else (-90.0, 90.0)):
            expected = euler_rotation(order, (25.0, pole, 40.0))
            result = decompose(column_major(affine(rotation=expected)), order=order)
            assert result.gimbal_lock and result.rotation[0] == 0.0, order
            assert max_difference(euler_rotation(order, result.rotation), expected) < 1e-12


@check("round trip in all 24 conventions, near the poles too")
def _():
    for order in CONVENTIONS:
        proper = order[0].lower() == order[2].lower()
        for middle in ((1e-9, 37.0, 180.0 - 1e-9) if proper else (-90.0 + 1e-9, 37.0, 90 - 1e-9)):
            rows = affine((1.0, -2.0, 3.0), euler_rotation(order, (-150.0, middle, 20.0)),
                          (2.0, -3.0, 4.0), (0.1, 0.2, 0.3))
            result = decompose(column_major(rows), order=order)
            rebuilt = rows_from_column_major(compose(result.translation, result.rotation,
                                                     result.scale, order, result.shear))
            assert relative_difference(rows, rebuilt) < 1e-12, order


@check("zero scale: degenerate, no NaN, proper rotation")
def _():
    result = decompose(column_major(affine((0.0, 7.0, 0.0), scale=(3.0, 0.0, 3.0))))
    assert result.summary() == "T=(0, 7, 0) R[xyz]=(0°, 0°, 0°) S=(3, 0, 3) degenerate"
    result = decompose(column_major(affine(rotation=rotation_about("x", 20.0),
                                           scale=(0.0, 0.0, 2.0))))
    assert result.kind == "degenerate" and not any(map(math.isnan, result.quaternion))


@check("shear")
def _():
    result = decompose(column_major(affine(shear=(0.5, 0.0, 0.0))))
    assert result.summary() == "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1) shear=(0.5, 0, 0)"


@check("perspective from glm's formulas; perspective * translate is projective")
def _():
    rows = glm_perspective(60.0, 1.5, 0.1, 100.0)
    assert decompose(column_major(rows)).summary() == (
        "perspective fovy=60° aspect=1.5 near=0.1 far=100 (right-handed, OpenGL depth [-1, 1] "
        "assumed)")
    moved = [list(row) for row in rows]
    moved[3][3] = 5.0  # glm issue #1422: the bottom row of P * translate(0, 0, -5)
    result = decompose(column_major(moved))
    assert result.kind == "projective" and result.rotation is None


@check("non-finite input names the first bad element and raises nothing")
def _():
    flat = column_major(affine())
    flat[6] = float("nan")
    flat[9] = float("inf")
    assert decompose(flat).summary() == "non-finite: nan at [6] (row 2, column 1)"


@check("float32 memory reads clean")
def _():
    rows = affine((1.0, 2.0, 3.0), rotation_about("z", 30.0), (2.0, 3.0, 4.0))
    memory = struct.unpack("16f", struct.pack("16f", *column_major(rows)))
    assert decompose(memory, dtype="float32").summary() == \
        "T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4)"


@check("ints, tuples and nested lists; as_dict is JSON")
def _():
    nested = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [4, 5, 6, 1]]
    result = decompose(nested)
    assert result.translation == (4.0, 5.0, 6.0)
    assert decompose(tuple(map(tuple, nested))).translation == (4.0, 5.0, 6.0)
    assert json.loads(json.dumps(result.as_dict(), allow_nan=False))["translation"] == [4, 5, 6]


@check("summary options: precision, ascii; a 3x3 has no T")
def _():
    rows = affine((1.0 / 3.0, 0.0, 0.0), rotation_about("z", 30.0))
    assert decompose(column_major(rows)).summary(precision=3, ascii=True) == \
        "T=(0.333, 0, 0) R[xyz]=(0deg, 0deg, 30deg) S=(1, 1, 1)"
    linear = [rows[r][c] for c in range(3) for r in range(3)]
    assert decompose(linear).summary() == "R[xyz]=(0°, 0°, 30°) S=(1, 1, 1)"


@check("the CLI's parser and exit statuses")
def _():
    output = io.StringIO()
    with contextlib.redirect_stdout(output):
        status = main(["{1,", "0,", "0,", "0,", "0,", "1,", "0,", "0,", "0,", "0,", "-1,", "0,",
                       "0,", "0,", "0,", "1}"])
    assert status == 0
    assert output.getvalue() == "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, -1) mirrored\n"
    with contextlib.redirect_stderr(io.StringIO()) as errors:
        assert main(["1", "2", "3"]) == 2
    assert errors.getvalue().count("\n") == 1


def run():
    for name, function in CHECKS:
        try:
            function()
        except AssertionError:
            print("FAILED: " + name, file=sys.stderr)
            raise
    print("ok %d checks on Python %s" % (len(CHECKS), sys.version.split()[0]))


if __name__ == "__main__":
    run()
