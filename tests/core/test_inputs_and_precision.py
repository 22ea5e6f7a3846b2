"""Issue 2 item 5: non-finite input, float32 noise, and the input types accepted."""

import json
import math
import struct

import numpy
import pytest

from builders import affine, column_major, euler_rotation, float32, rotation_about
from matrix_decompose import NON_FINITE, decompose

WORLD = affine((1.0, 2.0, 3.0), rotation_about("z", 30.0), (2.0, 3.0, 4.0))
WORLD_SUMMARY = "T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4)"


# --- non-finite ------------------------------------------------------------------------------

@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
@pytest.mark.parametrize("index", [0, 6, 12, 15])
def test_non_finite_anywhere_names_the_first_bad_element(bad, index):
    flat = column_major(WORLD)
    flat[index] = bad
    if index != 15:
        flat[15] = math.nan  # a later bad element must not be the one named
    result = decompose(flat)  # must not raise
    assert result.kind == NON_FINITE
    assert result.bad_element == index
    for part in (result.translation, result.rotation, result.scale, result.shear,
                 result.quaternion, result.axis_angle, result.projection, result.determinant,
                 result.residual):
        assert part is None
    row, column = index % 4, index // 4  # column-major memory
    text = result.summary()
    assert text == "non-finite: %s at [%d] (row %d, column %d)" % (bad, index, row, column)
    json.dumps(result.as_dict(), allow_nan=False)


def test_non_finite_in_row_major_names_row_and_column():
    flat = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, math.inf, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]
    result = decompose(flat, layout="row-major")
    assert result.summary() == "non-finite: inf at [6] (row 1, column 2)"


def test_non_finite_fixture_case():
    # tests/fixtures/matrices.cpp "broken": nan at [6] (row 2, column 1), column-major
    flat = column_major(affine())
    flat[6] = math.nan
    assert decompose(flat).summary() == "non-finite: nan at [6] (row 2, column 1)"


def test_huge_finite_values_are_not_called_non_finite():
    # their sum overflows to inf, yet every element is finite
    flat = column_major(affine((1e308, 1e308, 1e308)))
    result = decompose(flat)
    assert result.kind != NON_FINITE
    assert result.translation == (1e308, 1e308, 1e308)


# --- float32 noise reads clean ---------------------------------------------------------------

def test_float32_rounded_input_reads_clean():
    flat = [float32(v) for v in column_major(WORLD)]
    assert flat != column_major(WORLD)  # the rounding really happened
    # as float64 with some number not a float32 it would be noisy; all float32: read so
    assert decompose(flat).read_as == "float32" and decompose(flat).summary() == WORLD_SUMMARY
    result = decompose(flat, dtype="float32")
    assert result.summary() == WORLD_SUMMARY  # ... clean as float32
    assert result.shear == (0.0, 0.0, 0.0)


def test_float32_struct_memory_reads_clean():
    memory = struct.pack("16f", *column_major(WORLD))
    result = decompose(struct.unpack("16f", memory), dtype="float32")
    assert result.summary() == WORLD_SUMMARY


def test_float32_chained_products_read_clean():
    # ten float32 products of 3 degree turns, then translate and scale in float32
    step = numpy.array(rotation_about("z", 3.0), dtype=numpy.float32)
    rotation = numpy.eye(3, dtype=numpy.float32)
    for _ in range(10):
        rotation = rotation @ step
    assert rotation.dtype == numpy.float32
    drift = numpy.abs(rotation.astype(float) - numpy.array(rotation_about("z", 30.0))).max()
    assert drift > 1e-8  # the chain carries float32 noise
    matrix = numpy.eye(4, dtype=numpy.float32)
    matrix[:3, :3] = rotation @ numpy.diag(numpy.array([2, 3, 4], dtype=numpy.float32))
    matrix[:3, 3] = [1, 2, 3]
    memory = matrix.T.copy()  # column-major, as glm stores it
    assert decompose(memory).summary() == WORLD_SUMMARY  # a float32 array is float32 data
    assert decompose(memory.reshape(16).tolist(), dtype="float32").summary() == WORLD_SUMMARY


def test_float32_rotations_with_several_angles_read_clean():
    rows = affine((-4.0, 5.5, 0.0), euler_rotation("xyz", (10.0, 20.0, 30.0)), (1.0, 1.0, 1.0))
    result = decompose([float32(v) for v in column_major(rows)], dtype="float32")
    assert result.summary() == "T=(-4, 5.5, 0) R[xyz]=(10°, 20°, 30°) S=(1, 1, 1)"


def test_float32_gimbal_lock_reads_clean():
    rows = affine(rotation=euler_rotation("xyz", (0.0, 90.0, 30.0)))
    result = decompose([float32(v) for v in column_major(rows)], dtype="float32")
    assert result.summary() == "T=(0, 0, 0) R[xyz]=(0°, 90°, 30°) S=(1, 1, 1) gimbal-lock"


def test_float32_zero_scale_noise_reads_degenerate():
    # column y is column x times 0.5 plus column z, rounded to float32: dependent up to noise
    rows = affine((0.0, 0.0, 0.0), rotation_about("z", 30.0), (2.0, 1.0, 4.0))
    for row in rows[:3]:
        row[1] = float32(float32(0.5 * row[0]) + row[2])
    result = decompose([float32(v) for v in column_major(rows)], dtype="float32")
    assert result.kind == "degenerate"
    assert result.scale[2] == 0.0  # Gram--Schmidt in x, y, z order: z is the dependent one
    # while a short column of its own keeps its scale (issue 8 item 1)
    rows = affine((0.0, 0.0, 0.0), rotation_about("z", 30.0), (2.0, 1e-7, 4.0))
    result = decompose([float32(v) for v in column_major(rows)], dtype="float32")
    assert result.kind == "affine" and abs(result.scale[1] - 1e-7) < 1e-13


def test_float32_caps_printed_precision():
    flat = [float32(v) for v in column_major(affine((1.0 / 3.0, 0.0, 0.0)))]
    assert decompose(flat, dtype="float32").summary(precision=17).startswith("T=(0.333333, ")
    # float64 data that are all float32 read as float32 (issue 8 item 1) ...
    assert decompose(flat).summary(precision=17).startswith("T=(0.333333, ")
    # ... and real float64 data keeps its 17 digits
    assert decompose(flat[:12] + [1.0 / 3.0] + flat[13:]).summary(precision=17).startswith(
        "T=(0.33333333333333331")


def test_unknown_dtype_is_refused():
    with pytest.raises(ValueError):
        decompose(column_major(WORLD), dtype="float16")


# --- input types -----------------------------------------------------------------------------

def _column_major_int_identity_translated():
    return [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1]


@pytest.mark.parametrize("convert", [
    list, tuple,
    lambda flat: [[flat[c * 4 + r] for r in range(4)] for c in range(4)],          # nested lists
    lambda flat: tuple(tuple(flat[c * 4 + r] for r in range(4)) for c in range(4)),  # nested tuples
    lambda flat: [float(v) for v in flat],
    lambda flat: numpy.array(flat, dtype=numpy.float64),
    lambda flat: numpy.array(flat, dtype=numpy.float32),
    lambda flat: numpy.array(flat, dtype=numpy.float64).reshape(4, 4),
    lambda flat: numpy.array(flat, dtype=numpy.float32).reshape(4, 4),
    lambda flat: numpy.array(flat, dtype=numpy.int64),
    lambda flat: [numpy.float32(v) for v in flat],
], ids=["list-int", "tuple-int", "nested-list", "nested-tuple", "floats", "np-f64", "np-f32",
        "np-f64-4x4", "np-f32-4x4", "np-int", "np-scalars"])
def test_accepts_every_input_type(convert):
    result = decompose(convert(_column_major_int_identity_translated()))
    assert result.translation == (4.0, 5.0, 6.0)
    assert all(type(v) is float for v in result.translation + result.scale + result.rotation)
    assert result.summary() == "T=(4, 5, 6) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)"
    json.dumps(result.as_dict())


def test_numpy_dtype_is_detected():
    flat = _column_major_int_identity_translated()
    assert decompose(numpy.array(flat, dtype=numpy.float32)).dtype == "float32"
    assert decompose(numpy.array(flat, dtype=numpy.float64)).dtype == "float64"
    assert decompose(flat).dtype == "float64"
    assert decompose(flat, dtype="float32").dtype == "float32"


def test_nested_numpy_array_is_memory_order_not_math_order():
    # a 4x4 nested input is read in memory order: for column-major, each inner list is a column
    memory = numpy.array(column_major(WORLD)).reshape(4, 4)
    assert decompose(memory).translation == (1.0, 2.0, 3.0)
    assert decompose(numpy.array(WORLD), layout="row-major").translation == (1.0, 2.0, 3.0)


@pytest.mark.parametrize("count", [0, 8, 15, 17])
def test_wrong_count_raises_value_error(count):
    with pytest.raises(ValueError):
        decompose([1.0] * count)


def test_unknown_order_raises_value_error():
    with pytest.raises(ValueError):
        decompose(column_major(WORLD), order="xxy")
