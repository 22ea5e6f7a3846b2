"""NaN and infinity anywhere read ``non-finite``, naming the element: decompose catches them
where they would show (the bottom row, a column's length, the translation), so every place
of every shape and layout is checked, beside finite numbers whose sums overflow."""

import math

import pytest

from builders import affine, column_major, rotation_about
from matrix_decompose import NON_FINITE, decompose

WORLD = affine((1.0, 2.0, 3.0), rotation_about("z", 30.0), (2.0, 3.0, 4.0))


def _stored(rows, count, layout):
    """``count`` (16, 12 or 9) numbers of the 4x4 ``rows`` in ``layout`` memory order."""
    size_rows, size_columns = {16: (4, 4), 12: (3, 4), 9: (3, 3)}[count]
    if layout == "column-major":
        return [rows[r][c] for c in range(size_columns) for r in range(size_rows)]
    return [rows[r][c] for r in range(size_rows) for c in range(size_columns)]


@pytest.mark.parametrize("depth", ["gl", "d3d"])
@pytest.mark.parametrize("layout", ["column-major", "row-major"])
@pytest.mark.parametrize("count", [16, 12, 9])
@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_every_place_of_every_shape_reads_non_finite(bad, count, layout, depth):
    for index in range(count):
        flat = _stored(WORLD, count, layout)
        flat[index] = bad
        result = decompose(flat, layout=layout, depth=depth)
        assert (result.kind, result.bad_element) == (NON_FINITE, index), (index, result)
        assert result.translation is None and result.rotation is None
        assert result.summary().startswith("non-finite: %s at [%d]" % (bad, index))


@pytest.mark.parametrize("dtype", [None, "float32"])
def test_first_of_several_is_named(dtype):
    for first in range(15):
        flat = column_major(WORLD)
        flat[first], flat[15] = math.inf, math.nan
        result = decompose(flat, dtype=dtype)
        assert (result.kind, result.bad_element) == (NON_FINITE, first)
        assert (result.dtype, result.read_as) == ((dtype or "float64"),) * 2


@pytest.mark.parametrize("translation", [(1e308, 1e308, 0.0), (-1e308, -1e308, -1e308)])
def test_a_translation_whose_sum_overflows_is_finite(translation):
    result = decompose(column_major(affine(translation, rotation_about("x", 90.0))))
    assert result.kind != NON_FINITE
    assert result.translation == translation
    assert result.summary().startswith("T=(%g, %g, %g) R[xyz]=(90°, 0°, 0°)" % translation)
