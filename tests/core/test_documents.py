"""matrix EXPR --json's documents (matrix_decompose.document, readout.document_or_marker):
every kind of reading, and every marker, gives a document that the schema in schema/
validates, that JSON can carry without NaN, and whose numbers are those of the values the
builders composed (tests/core/builders.py, not the decomposer)."""

import json
import math
import os
import struct

import pytest

from debugger_common import readout
from debugger_common.catalog import MatrixType
from debugger_common.settings import Settings
from matrix_decompose.decomposition import decompose
from matrix_decompose.planar import decompose_planar
from matrix_decompose.quaternion import (read_dual_quaternion, read_quaternion, read_rotator,
                                         read_trs)

import builders

jsonschema = pytest.importorskip("jsonschema", reason="jsonschema not installed "
                                 "(scripts/install-deps.sh --test)")

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
with open(os.path.join(ROOT, "schema", "matrix-reading.schema.json"), encoding="utf-8") as _file:
    SCHEMA = json.load(_file)
GLM = MatrixType("glm", "float", (4, 4), "column-major", 0)
NAN, INF = float("nan"), float("inf")

TRS = builders.affine((1, 2, 3), builders.euler_rotation("xyz", (0, 0, 30)), (2, 3, 4))
HALF = math.radians(15)
READINGS = {
    "trs": lambda: decompose(builders.column_major(TRS)),
    "mirrored": lambda: decompose(builders.column_major(builders.affine((0, 0, 0), None,
                                                                        (1, 1, -1)))),
    "sheared": lambda: decompose(builders.column_major(
        builders.affine((0, 0, 0), None, (1, 1, 1), (0.5, 0, 0)))),
    "degenerate": lambda: decompose(builders.column_major(builders.affine((0, 7, 0), None,
                                                                          (3, 0, 3)))),
    "gimbal": lambda: decompose(builders.column_major(builders.affine(
        (0, 0, 0), builders.euler_rotation("xyz", (0, 90, 30))))),
    "3x3": lambda: decompose([2, 0, 0, 0, 3, 0, 0, 0, 4]),
    "perspective": lambda: decompose(builders.column_major(
        builders.glm_perspective(60, 1.5, 0.1, 100))),
    "infinite": lambda: decompose(builders.column_major(
        builders.glm_infinite_perspective(45, 1, 0.5))),
    "orthographic": lambda: decompose(builders.column_major(
        [[2 / 1920, 0, 0, -1], [0, -2 / 1080, 0, 1], [0, 0, -1, 0], [0, 0, 0, 1]])),
    "homogeneous": lambda: decompose([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2]),
    "zero": lambda: decompose([0.0] * 16),
    "projective": lambda: decompose([1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]),
    "nan": lambda: decompose([1, 0, 0, 0, 0, 1, NAN, 0, 0, 0, 1, 0, 0, 0, 0, 1]),
    "inf": lambda: decompose([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -INF, 0, 0, 1]),
    "quaternion": lambda: read_quaternion((math.cos(HALF), 0, 0, math.sin(HALF))),
    "not unit": lambda: read_quaternion((2, 0, 0, 0)),
    "zero quaternion": lambda: read_quaternion((0, 0, 0, 0)),
    "nan quaternion": lambda: read_quaternion((1, 0, NAN, 0)),
    "trs struct": lambda: read_trs((1, 2, 3, math.cos(HALF), 0, 0, math.sin(HALF), 2, 2, -2)),
    "dual quaternion": lambda: read_dual_quaternion((1, 0, 0, 0, 0, 0.5, 1, 1.5)),
    "rotator": lambda: read_rotator((10, 20, 30)),
    "inf rotator": lambda: read_rotator((10, INF, 30)),
    "2d": lambda: decompose_planar((2 * math.cos(math.radians(30)), 2 * math.sin(math.radians(30)),
                                    -3 * math.sin(math.radians(30)),
                                    3 * math.cos(math.radians(30)), 5, 6)),
    "2d mirrored": lambda: decompose_planar((-1, 0, 0, 1, 0, 0)),
    "2d degenerate": lambda: decompose_planar((0, 0, 0, 1, 0, 0)),
    "2d projective": lambda: decompose_planar((1, 0, 0, 1, 0, 0, 0.5, 0, 1)),
    "2d nan": lambda: decompose_planar((1, 0, NAN, 1, 0, 0)),
}


def _document(name):
    found = READINGS[name]().document()
    found.update(schema="matrix-reading/1", expression=name, type=readout._type_part(None, None))
    return found


@pytest.mark.parametrize("name", sorted(READINGS))
def test_every_reading_gives_a_document_the_schema_validates(name):
    found = _document(name)
    text = json.dumps(found, sort_keys=True, allow_nan=False)  # raises on a bare NaN
    jsonschema.validate(json.loads(text), SCHEMA)
    assert found["summary"] == READINGS[name]().summary()
    assert (found["marker"] is not None) == (found["kind"] == "non-finite")


def test_the_parts_are_those_the_builders_composed():
    found = _document("trs")
    assert found["translation"] == [1.0, 2.0, 3.0] and found["scale"] == [2.0, 3.0, 4.0]
    assert found["rotation"]["order"] == "xyz" and found["rotation"]["euler"] == [0.0, 0.0, 30.0]
    assert found["rotation"]["quaternion"] == pytest.approx([math.cos(HALF), 0, 0, math.sin(HALF)])
    assert found["rotation"]["angle"] == pytest.approx(30.0) and \
        found["rotation"]["axis"] == [0.0, 0.0, 1.0]
    assert found["matrix"] == [list(row) for row in TRS]
    assert found["flags"] == ["non-uniform-scale"] and found["determinant"] == pytest.approx(24)
    mirrored = _document("mirrored")
    assert mirrored["flags"] == ["mirrored"] and mirrored["scale"] == [1.0, 1.0, -1.0]


def test_a_projection_gives_its_parameters_in_degrees_and_its_depth_range():
    projection = _document("perspective")["projection"]
    assert projection["fovy"] == pytest.approx(60) and projection["aspect"] == pytest.approx(1.5)
    assert projection["near"] == pytest.approx(0.1) and projection["far"] == pytest.approx(100)
    assert projection["handedness"] == "right" and projection["depth_range"] == [-1.0, 1.0]
    assert _document("infinite")["projection"]["far"] == "inf"


def test_non_finite_numbers_are_strings_and_the_bad_element_is_named():
    found = _document("nan")
    assert found["matrix"][2][1] == "nan" and found["values"][6] == "nan"
    assert found["bad_element"] == {"index": 6, "row": 2, "column": 1, "name": None,
                                    "value": "nan"}
    assert found["marker"] == {"kind": "non-finite", "text": found["summary"]}
    assert _document("inf")["values"][12] == "-inf"
    assert _document("nan quaternion")["bad_element"]["name"] == "y"


def test_a_2d_transform_gives_its_planar_reading():
    planar = _document("2d")["planar"]
    assert planar["translation"] == [5.0, 6.0] and planar["scale"] == pytest.approx([2.0, 3.0])
    assert planar["rotation"] == pytest.approx(30.0) and planar["shear"] == 0.0
    assert _document("2d mirrored")["flags"] == ["mirrored"]


def test_a_float32_reading_is_given_to_its_precision():
    data = struct.pack("=16f", *builders.column_major(TRS))
    found = readout.document_or_marker(GLM, data, "world", "glm::mat4", Settings())
    jsonschema.validate(found, SCHEMA)
    assert found["scale"] == [2.0, 3.0, 4.0] and found["rotation"]["euler"] == [0.0, 0.0, 30.0]
    assert found["values"] == [builders.float32(v) for v in builders.column_major(TRS)]
    assert found["type"] == {"name": "glm::mat4", "kind": "matrix", "layout": "column-major",
                             "scalar": "float32", "read_as": "float32", "shape": [4, 4],
                             "layout_assumed": False}


@pytest.mark.parametrize("problem, kind", [
    (lambda: readout.value_document("m", "Plain", None, bytes), "not-a-matrix"),
    (lambda: readout.value_document("m", "glm::mat4", GLM, _unreadable), "unreadable"),
    (lambda: readout.value_document("m", "glm::mat4", GLM, _optimized_out), "optimized-out"),
    (lambda: readout.document_or_marker(GLM, b"\0" * 8, "m", "glm::mat4"), "error"),
    (lambda: readout.marker_document("m", "<matrix: No symbol>", "cannot-evaluate"),
     "cannot-evaluate"),
    (lambda: readout.value_document("m", "Half", MatrixType("user", "float", (4, 4), None, 0,
                                                            "incomplete"), bytes), "incomplete"),
])
def test_every_marker_gives_a_document(problem, kind):
    found = problem()
    jsonschema.validate(json.loads(json.dumps(found, allow_nan=False)), SCHEMA)
    assert found["marker"]["kind"] == kind and found["summary"] == found["marker"]["text"]
    assert found["kind"] is None and found["matrix"] is None


def _unreadable():
    raise readout.unreadable(64, 0x1000)


def _optimized_out():
    raise readout.Unreadable("optimized out")


def test_a_plain_array_that_fits_both_layouts_says_which_it_assumed():
    plain = MatrixType("arrays", "float", (4, 4), None, 0)
    rows = builders.affine((0, 0, 0), builders.euler_rotation("xyz", (0, 0, 30)), (1, 1, 1))
    data = struct.pack("=16f", *builders.column_major(rows))
    found = readout.document_or_marker(plain, data, "a", "float [16]", Settings())
    jsonschema.validate(found, SCHEMA)
    assert found["summary"] == readout.summary_or_marker(plain, data, Settings())
    assert found["summary"].endswith("(column-major assumed)")
    assert found["type"]["layout"] == "column-major" and found["type"]["layout_assumed"]
    assert any("the other layout fits too" in note for note in found["notes"])


def test_the_examples_in_schema_validate():
    """schema/examples/: what the real GDB printed on tests/fixtures/json_readings.cpp, kept
    for readers of the schema (the VS Code view among them)."""
    folder = os.path.join(ROOT, "schema", "examples")
    with open(os.path.join(ROOT, "schema", "matrix-scan.schema.json"), encoding="utf-8") as file:
        scan_schema = json.load(file)
    names = sorted(os.listdir(folder))
    assert len(names) >= 8
    for name in names:
        with open(os.path.join(folder, name), encoding="utf-8") as handle:
            documents = [json.loads(line) for line in handle] if name.endswith(".jsonl") \
                else [json.load(handle)]
        for found in documents:
            jsonschema.validate(found, SCHEMA if name.startswith("reading-") else scan_schema)
