"""Issue 2 item 6 (the one-line summary) and item 3's as_dict (JSON-ready)."""

import json
import math
import re

import pytest

from builders import affine, column_major, euler_rotation, rotation_about
from matrix_decompose import decompose


def summary_of(rows, **keywords):
    options = {k: keywords.pop(k) for k in ("precision", "ascii") if k in keywords}
    return decompose(column_major(rows), **keywords).summary(**options)


def test_order_is_translation_rotation_scale():
    rows = affine((1.0, 2.0, 3.0), euler_rotation("xyz", (10.0, 20.0, 30.0)), (2.0, 3.0, 4.0))
    assert summary_of(rows) == "T=(1, 2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, 4)"


def test_rotation_label_names_the_order():
    rows = affine(rotation=euler_rotation("ZYX", (10.0, 20.0, 30.0)))
    assert summary_of(rows, order="ZYX") == "T=(0, 0, 0) R[ZYX]=(10°, 20°, 30°) S=(1, 1, 1)"


def test_six_significant_digits_by_default_and_a_precision_option():
    rows = affine((math.pi, -1.0 / 3.0, 123456789.0), rotation_about("x", 100.0 / 7.0))
    assert summary_of(rows) == ("T=(3.14159, -0.333333, 1.23457e+08) R[xyz]=(14.2857°, 0°, 0°) "
                                "S=(1, 1, 1)")
    assert summary_of(rows, precision=3) == ("T=(3.14, -0.333, 1.23e+08) R[xyz]=(14.3°, 0°, 0°) "
                                             "S=(1, 1, 1)")
    assert summary_of(rows, precision=10).startswith("T=(3.141592654, -0.3333333333, 123456789)")


def test_negative_zero_and_rounding_noise_print_as_zero():
    rows = affine((-0.0, -1e-300, 1.0), rotation_about("z", 30.0), (2.0, 3.0, 4.0))
    # R computed from cos/sin carries ~1e-16 noise into the x and y angles; -1e-300 is
    # within rounding of the translation's length (1)
    assert summary_of(rows) == "T=(0, 0, 1) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4)"
    assert "-0" not in summary_of(affine(rotation=rotation_about("x", -1e-20)))


def test_small_but_real_values_are_not_zeroed():
    rows = affine((1e-6, 0.0, 0.0), rotation_about("x", 1e-4))
    assert summary_of(rows) == "T=(1e-06, 0, 0) R[xyz]=(0.0001°, 0°, 0°) S=(1, 1, 1)"


@pytest.mark.parametrize("rows, flags", [
    (affine(scale=(1.0, 1.0, -1.0)), ["mirrored"]),
    (affine(shear=(0.5, 0.0, 0.0)), ["shear=(0.5, 0, 0)"]),
    (affine(rotation=euler_rotation("xyz", (0.0, 90.0, 30.0))), ["gimbal-lock"]),
    (affine(scale=(3.0, 0.0, 3.0)), ["degenerate"]),
    (affine(rotation=euler_rotation("xyz", (0.0, -90.0, 0.0)), scale=(0.0, 1.0, 1.0),
            shear=(0.0, 0.0, 0.25)), ["shear=(0, 0, 0.25)", "gimbal-lock", "degenerate"]),
    # (1, 1, -1) here would tie with (-1, 1, 1): both leave 90 degrees; (1, -1, 1) does not
    (affine(rotation=euler_rotation("xyz", (0.0, 90.0, 0.0)), scale=(1.0, -1.0, 1.0),
            shear=(0.25, 0.0, 0.0)), ["mirrored", "shear=(0.25, 0, 0)", "gimbal-lock"]),
    (affine((1.0, 2.0, 3.0)), []),
])
def test_flags_follow_only_when_they_apply_in_order(rows, flags):
    match = re.fullmatch(r"T=\([^)]*\) R\[xyz\]=\([^)]*\) S=\([^)]*\)(.*)", summary_of(rows))
    assert match, summary_of(rows)
    assert match.group(1) == "".join(" " + flag for flag in flags)


def test_ascii_option_writes_deg():
    rows = affine(rotation=rotation_about("z", 30.0))
    assert summary_of(rows, ascii=True) == "T=(0, 0, 0) R[xyz]=(0deg, 0deg, 30deg) S=(1, 1, 1)"
    assert summary_of(rows, ascii=True).isascii()


def test_3x3_has_no_translation():
    rows = affine(rotation=rotation_about("x", 45.0), scale=(2.0, 2.0, 2.0))
    linear = [rows[r][c] for c in range(3) for r in range(3)]
    assert decompose(linear).summary() == "R[xyz]=(45°, 0°, 0°) S=(2, 2, 2)"


# --- as_dict ---------------------------------------------------------------------------------

@pytest.mark.parametrize("flat", [
    column_major(affine((1.0, 2.0, 3.0), rotation_about("z", 30.0), (2.0, 3.0, -4.0),
                        (0.1, 0.0, 0.0))),
    column_major(affine(scale=(0.0, 0.0, 1.0))),
    [math.nan] + [0.0] * 15,
    [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.5, 0.0, 0.0, 0.0, 1.0],
], ids=["affine", "degenerate", "non-finite", "projective"])
def test_as_dict_is_json_ready(flat):
    result = decompose(flat)
    data = result.as_dict()
    text = json.dumps(data, allow_nan=False)
    back = json.loads(text)
    assert back["kind"] == result.kind
    assert back["summary"] == result.summary()
    for key in ("translation", "rotation", "scale", "quaternion", "axis_angle", "shear",
                "mirrored", "gimbal_lock", "determinant", "residual", "projection", "warnings",
                "order", "layout", "dtype"):
        assert key in back


def test_as_dict_values_match_the_result():
    rows = affine((1.0, 2.0, 3.0), rotation_about("z", 90.0), (2.0, 3.0, 4.0))
    result = decompose(column_major(rows))
    back = json.loads(json.dumps(result.as_dict()))
    assert back["translation"] == [1.0, 2.0, 3.0]
    assert back["matrix"] == rows
    assert [round(q, 12) for q in back["quaternion"]] == [round(math.sqrt(0.5), 12), 0.0, 0.0,
                                                           round(math.sqrt(0.5), 12)]
    assert abs(back["axis_angle"]["angle"] - 90.0) < 1e-12
    assert [round(a, 12) for a in back["axis_angle"]["axis"]] == [0.0, 0.0, 1.0]
    assert abs(back["determinant"] - 24.0) < 1e-12


def test_as_dict_names_the_bad_element():
    flat = column_major(affine())
    flat[13] = -math.inf
    back = json.loads(json.dumps(decompose(flat).as_dict(), allow_nan=False))
    assert back["bad_element"] == {"index": 13, "row": 1, "column": 3, "value": "-inf"}
    assert back["rotation"] is None and back["residual"] is None


def test_children_parts_are_cleaned_of_rounding_noise():
    # translate(1, 2, 3) * rotate(30°, z) * scale(2, 3, 4)
    import math
    import struct

    from debugger_common import readout
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    flat = [2 * c, 2 * s, 0, 0, -3 * s, 3 * c, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1]
    parts = dict(readout.children(decompose(flat)))
    assert parts["translation"] == (1.0, 2.0, 3.0)
    assert parts["rotation"] == (0.0, 0.0, 30.0)  # not 29.999999999999996, not -0.0
    assert parts["scale"] == (2.0, 3.0, 4.0)
    w, x, y, z = parts["quaternion"]
    assert (x, y) == (0.0, 0.0) and abs(w - math.cos(math.radians(15))) < 1e-15
    assert abs(z - math.sin(math.radians(15))) < 1e-15  # a real value keeps its digits
    assert parts["row0"] == tuple(flat[0::4])  # the rows stay the stored numbers
    # float32: only noise around 0 is cleaned; float32 display does the rest
    flat32 = struct.unpack("16f", struct.pack("16f", *flat))
    parts32 = dict(readout.children(decompose(flat32, dtype="float32")))
    assert parts32["rotation"][:2] == (0.0, 0.0) and abs(parts32["rotation"][2] - 30) < 1e-5
    assert struct.unpack("3f", struct.pack("3f", *parts32["scale"])) == (2.0, 3.0, 4.0)
