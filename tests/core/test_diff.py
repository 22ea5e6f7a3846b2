"""matrix diff's core: B*A^-1 and A^-1*B against matrices built from known parts."""

import math

from matrix_decompose import diff

from debugger_common import commands
from debugger_common.commands import UsageError
from matrix_decompose.decomposition import decompose

import builders
import pytest


def _decomposed(rows, dtype="float64"):
    return decompose(builders.column_major(rows), dtype=dtype)


def test_both_frames_recover_the_transform_that_was_applied():
    a = builders.affine((1, 2, 3), builders.euler_rotation("xyz", (0, 0, 30)), (2, 2, 2))
    change = builders.affine((5, 0, 0), builders.euler_rotation("xyz", (0, 0, 20)))
    parent = diff.diff_report(_decomposed(a), _decomposed(builders.matmul(change, a)))
    assert "B*A^-1 (parent frame):     T=(5, 0, 0) R[xyz]=(0°, 0°, 20°) S=(1, 1, 1)" in parent
    assert "20° about (0, 0, 1)" in parent
    own = diff.diff_report(_decomposed(a), _decomposed(builders.matmul(a, change)),
                           names=("$1", "$2"))
    assert "$1^-1*$2 ($1's frame):     T=(5, 0, 0) R[xyz]=(0°, 0°, 20°) S=(1, 1, 1)" in own
    b = builders.matmul(a, change)
    largest = max(abs(b[r][c] - a[r][c]) for r in range(4) for c in range(4))
    assert "largest element difference: %.6g" % largest in own


def test_float32_data_reads_at_float32_precision():
    a = builders.affine((0.1, 0.2, 0.3), builders.euler_rotation("xyz", (10, 20, 30)))
    b = builders.affine((0.1, 0.2, 0.3), builders.euler_rotation("xyz", (10, 20, 30)))
    a32 = [[builders.float32(v) for v in row] for row in a]
    text = diff.diff_report(_decomposed(a32, "float32"), _decomposed(b))
    assert "(4x4, float32)" in text
    assert "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)" in text  # noise is not a change


def test_no_transform_between_singular_or_projective_matrices():
    a = builders.affine((1, 2, 3), None, (1, 0, 1))
    b = builders.identity()
    assert "no transform between them: A is singular (degenerate)" in \
        diff.diff_report(_decomposed(a), _decomposed(b))
    p = builders.glm_perspective(60, 1.5, 0.1, 100)
    text = diff.diff_report(_decomposed(b), _decomposed(p))
    assert "no transform between them: B is projective" in text
    assert "largest element difference" in text
    nan = builders.identity()
    nan[0][0] = math.nan
    assert "largest element difference: nan at row 0, column 0" in \
        diff.diff_report(_decomposed(nan), _decomposed(b))


def test_shapes_must_match():
    three = decompose([1, 0, 0, 0, 1, 0, 0, 0, 1])
    assert diff.diff_report(three, _decomposed(builders.identity())).startswith(
        "<matrix: A is 3x3 and B is 4x4")
    assert "R[xyz]=(0°, 0°, 90°)" in diff.diff_report(
        three, decompose([0, 1, 0, -1, 0, 0, 0, 0, 1]))


def test_arguments():
    assert commands.parse_diff_command("bones[1] 'a + b'") == ("bones[1]", "a + b")
    with pytest.raises(UsageError):
        commands.parse_diff_command("only_one")


def test_other_kinds_get_a_marker_not_an_exception():
    from matrix_decompose.quaternion import read_quaternion
    quaternion = read_quaternion((0.0, 0.0, 0.0, 1.0))
    text = diff.diff_report(quaternion, _decomposed(builders.identity()), names=("q", "m"))
    assert text == "<matrix: matrix diff takes two matrices: q is a quaternion>"
