"""`matrix EXPR --json` and `matrix scan EXPR --json` in the real debuggers (GDB 13, GDB 18,
LLDB 16; LLDB 23 with MATRIX_LLDB=/opt/lldb23/bin/lldb) on tests/fixtures/json_readings.cpp.

Every document and every scan line must validate against the schemas in schema/; their
numbers must be those glm and cairo built (the program prints them, "ORACLE {...}", before
it stops) and, for angles and quaternions, those scipy reads off glm's own matrix; and every
debugger must print the same documents.
"""

import functools
import json
import math
import os
import struct
import subprocess
import sys

import pytest

TESTS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [TESTS, os.path.join(TESTS, "gdb"), os.path.join(TESTS, "lldb")]

import gdb_harness  # noqa: E402
import lldb_harness  # noqa: E402
import scan_json  # noqa: E402
import support  # noqa: E402

jsonschema = pytest.importorskip("jsonschema", reason="jsonschema not installed "
                                 "(scripts/install-deps.sh --test)")
np = pytest.importorskip("numpy", reason="numpy not installed (scripts/install-deps.sh --test)")
Rotation = pytest.importorskip("scipy.spatial.transform",
                               reason="scipy not installed (scripts/install-deps.sh --test)"
                               ).Rotation

NAMES = ("world", "mirror", "projection", "rotation", "sheet", "broken", "nosuch", "*dangling",
         "crowd")
MARKERS = {"nosuch": "cannot-evaluate", "*dangling": "unreadable", "crowd": "not-a-matrix"}
SCANS = ("crowd", "trio", "world")
SCHEMAS = {name: os.path.join(support.ROOT, "schema", "matrix-%s.schema.json" % name)
           for name in ("reading", "scan")}
DEBUGGERS = ("gdb13", "gdb18", "lldb")


def _schema(name):
    with open(SCHEMAS[name], encoding="utf-8") as handle:
        return json.load(handle)


@functools.lru_cache(maxsize=None)
def _program():
    return support.build("json_readings.cpp", libraries=("-lcairo",))


@functools.lru_cache(maxsize=None)
def _oracle():
    """What glm and cairo built: the program's own "ORACLE {...}" line."""
    out = subprocess.run([_program()], capture_output=True, text=True, timeout=60).stdout
    line = next(line for line in out.splitlines() if line.startswith("ORACLE "))
    return json.loads(line[len("ORACLE "):])


def _json_lines(lines):
    return [json.loads(line) for line in lines if line.startswith("{")]


@functools.lru_cache(maxsize=None)
def _printed(debugger):
    """({name: document}, {name: [scan lines]}) one debugger printed."""
    readings = ["matrix %s --json" % name for name in NAMES]
    scans = ["matrix scan %s --json" % name for name in SCANS]
    if debugger == "lldb":
        if not lldb_harness.have_lldb():
            pytest.skip(lldb_harness.SKIP_REASON)
        run = lldb_harness.run(_program(), readings + scans)
        run.assert_clean()
        outputs = [_json_lines(run.output(command)) for command in readings + scans]
    else:
        gdb = gdb_harness.GDBS[debugger]()
        if gdb is None:
            pytest.skip(gdb_harness.SKIP_REASONS[debugger])
        # one run; each command's lines follow its "@@" mark
        lines, errors = gdb_harness.run(gdb, _program(), gdb_harness.STOP + [
            part for command in readings + scans for part in ("echo @@\\n", command)])
        assert not gdb_harness.NO_TRACEBACK.search(errors), errors
        sections = "\n".join(lines).split("@@\n")[1:]
        outputs = [_json_lines(section.splitlines()) for section in sections]
    assert len(outputs) == len(readings) + len(scans)
    documents = {}
    for name, found in zip(NAMES, outputs):
        assert len(found) == 1, found  # ONE document
        documents[name] = found[0]
    return documents, dict(zip(SCANS, outputs[len(NAMES):]))


def _float32(values):
    """The float32 numbers the program printed with %.9g (which tells every float32 apart)."""
    return [struct.unpack("=f", struct.pack("=f", value))[0] for value in values]


def _rows(columns):
    """glm's 16 float32 numbers (columns) as rows."""
    columns = _float32(columns)
    return [[columns[column * 4 + row] for column in range(4)] for row in range(4)]


def _unit_quaternion(rotation):
    x, y, z, w = rotation.as_quat()
    return [w, x, y, z] if w >= 0 else [-w, -x, -y, -z]


@pytest.mark.parametrize("debugger", DEBUGGERS)
def test_every_document_and_scan_line_validates(debugger):
    documents, scans = _printed(debugger)
    reading, scan_line = _schema("reading"), _schema("scan")
    for name, found in documents.items():
        jsonschema.validate(found, reading)
        assert found["expression"] == name
    for lines in scans.values():
        for line in lines:
            jsonschema.validate(line, scan_line)


@pytest.mark.parametrize("debugger", DEBUGGERS)
def test_a_trs_matrix_reads_as_glm_built_it(debugger):
    found, oracle = _printed(debugger)[0]["world"], _oracle()
    rows, built = _rows(oracle["world"]), oracle["built"]["world"]
    assert found["matrix"] == rows  # glm's own numbers, every bit
    assert found["translation"] == pytest.approx(built["T"], rel=1e-6)
    assert found["scale"] == pytest.approx(built["S"], rel=1e-6)
    assert found["rotation"]["order"] == "xyz"
    assert found["rotation"]["euler"] == pytest.approx(built["R"], abs=1e-5)
    linear = np.array(rows)[:3, :3] / np.array(built["S"])
    scipy = Rotation.from_matrix(linear)
    assert found["rotation"]["euler"] == pytest.approx(scipy.as_euler("xyz", degrees=True),
                                                       abs=1e-4)
    assert found["rotation"]["quaternion"] == pytest.approx(_unit_quaternion(scipy), abs=1e-6)
    assert found["rotation"]["angle"] == pytest.approx(
        math.degrees(np.linalg.norm(scipy.as_rotvec())), abs=1e-4)
    other = Rotation.from_euler("xyz", found["rotation"]["other_euler"], degrees=True)
    assert np.allclose(other.as_matrix(), scipy.as_matrix(), atol=1e-6)
    assert found["determinant"] == pytest.approx(np.linalg.det(np.array(rows)), rel=1e-6)
    assert found["type"]["name"] == "glm::mat4" and found["type"]["scalar"] == "float32"
    assert found["summary"] == "T=(1, 2, 3) R[xyz]=(0\N{DEGREE SIGN}, 0\N{DEGREE SIGN}, " \
        "30\N{DEGREE SIGN}) S=(2, 3, 4)"


@pytest.mark.parametrize("debugger", DEBUGGERS)
def test_a_mirrored_matrix_is_flagged(debugger):
    found, oracle = _printed(debugger)[0]["mirror"], _oracle()
    assert found["matrix"] == _rows(oracle["mirror"])
    assert found["scale"] == oracle["built"]["mirror"]["S"]
    assert found["translation"] == oracle["built"]["mirror"]["T"]
    assert "mirrored" in found["flags"]
    assert found["determinant"] == pytest.approx(np.linalg.det(np.array(found["matrix"])))


@pytest.mark.parametrize("debugger", DEBUGGERS)
def test_a_perspective_gives_the_parameters_glm_was_given(debugger):
    found, oracle = _printed(debugger)[0]["projection"], _oracle()
    built = oracle["built"]["projection"]
    assert found["matrix"] == _rows(oracle["projection"]) and found["kind"] == "projective"
    projection = found["projection"]
    assert projection["type"] == "perspective" and projection["handedness"] == "right"
    for key in ("fovy", "aspect", "near", "far"):
        assert projection[key] == pytest.approx(built[key], rel=1e-5), key
    assert projection["depth_range"] == [-1.0, 1.0] and projection["depth_assumed"]
    assert "perspective" in found["flags"]


@pytest.mark.parametrize("debugger", DEBUGGERS)
def test_a_quaternion_reads_as_glm_stored_it(debugger):
    found, oracle = _printed(debugger)[0]["rotation"], _oracle()
    stored = _float32(oracle["rotation"])  # w, x, y, z
    assert found["values"] == stored
    norm = math.sqrt(sum(value * value for value in stored))
    assert found["rotation"]["quaternion"] == pytest.approx([v / norm for v in stored], abs=1e-6)
    assert found["rotation"]["euler"] == pytest.approx(oracle["built"]["rotation"]["R"],
                                                       abs=1e-4)
    scipy = Rotation.from_quat(stored[1:] + stored[:1])
    assert np.allclose(np.array(found["matrix"])[:3, :3], scipy.as_matrix(), atol=1e-6)
    assert found["type"]["kind"] == "quaternion" and found["norm"] == pytest.approx(1, abs=1e-6)


@pytest.mark.parametrize("debugger", DEBUGGERS)
def test_a_2d_transform_gives_its_planar_reading(debugger):
    found, oracle = _printed(debugger)[0]["sheet"], _oracle()
    xx, yx, xy, yy, x0, y0 = oracle["sheet"]
    built = oracle["built"]["sheet"]
    assert found["planar"]["matrix"] == [[xx, xy, x0], [yx, yy, y0], [0.0, 0.0, 1.0]]
    assert found["planar"]["translation"] == pytest.approx(built["T"], rel=1e-12)
    assert found["planar"]["rotation"] == pytest.approx(built["R"], rel=1e-12)
    assert found["planar"]["scale"] == pytest.approx(built["S"], rel=1e-12)
    assert found["matrix"] == [[xx, xy, 0.0, x0], [yx, yy, 0.0, y0], [0.0, 0.0, 1.0, 0.0],
                               [0.0, 0.0, 0.0, 1.0]]
    assert found["type"]["kind"] == "2d" and found["type"]["scalar"] == "float64"


@pytest.mark.parametrize("debugger", DEBUGGERS)
def test_a_nan_matrix_is_a_marker_with_its_numbers(debugger):
    documents = _printed(debugger)[0]
    found, oracle = documents["broken"], _oracle()
    index = oracle["built"]["broken"]["index"]
    assert found["kind"] == "non-finite" and found["marker"]["kind"] == "non-finite"
    assert found["bad_element"]["index"] == index and found["values"][index] == "nan"
    expected = _float32(oracle["world"])
    expected[index] = "nan"
    assert found["values"] == expected
    assert found["translation"] is found["rotation"] is found["scale"] is None



@pytest.mark.parametrize("debugger", DEBUGGERS)
def test_what_has_no_reading_is_a_marker_document(debugger):
    documents = _printed(debugger)[0]
    for name, kind in MARKERS.items():
        found = documents[name]
        assert found["marker"]["kind"] == kind, (name, found["marker"])
        assert found["kind"] is None and found["matrix"] is None and found["values"] is None
        assert found["summary"] == found["marker"]["text"].strip() and \
            found["summary"].startswith("<matrix: ")


@pytest.mark.parametrize("debugger", DEBUGGERS)
def test_a_scan_gives_every_element_as_built(debugger):
    lines, oracle = _printed(debugger)[1]["crowd"], _oracle()["built"]["crowd"]
    assert [line["line"] for line in lines] == ["header", "chunk", "summary"]
    elements = scan_json.json_elements(lines)
    assert [element["index"] for element in elements] == list(range(oracle["count"]))
    for element in elements:
        i = element["index"]
        if i in oracle["non-finite"]:
            assert element["kind"] == "non-finite" and element["translation"] is None
            continue
        assert element["kind"] == "affine"
        assert element["translation"] == pytest.approx([i, 2 * i, -i], rel=1e-6)
        size = 1 + i % 3
        expected = [size, size, -size] if i in oracle["mirrored"] else [size] * 3
        assert element["scale"] == pytest.approx(expected, rel=1e-6)
        assert ("mirrored" in element["flags"]) == (i in oracle["mirrored"])
    summary = lines[-1]
    assert summary["done"] == summary["total"] == oracle["count"] and summary["complete"]
    assert [example["index"] for example in summary["examples"]["mirrored"]] == \
        oracle["mirrored"]
    assert summary["kinds"]["non-finite"] == len(oracle["non-finite"])
    assert lines[1]["progress"] == 1.0
    marker = _printed(debugger)[1]["world"]
    assert len(marker) == 1 and marker[0]["marker"]["kind"] == "not-a-container"


@pytest.mark.parametrize("debugger", DEBUGGERS[1:])
def test_every_debugger_prints_the_same_documents(debugger):
    first, other = _printed(DEBUGGERS[0]), _printed(debugger)
    for name in NAMES:
        if name in MARKERS:  # the reason is in each debugger's own words
            assert other[0][name]["marker"]["kind"] == first[0][name]["marker"]["kind"]
        else:
            assert other[0][name] == first[0][name], name
    for name in SCANS[:2]:
        for mine, theirs in zip(other[1][name], first[1][name]):
            if mine["line"] == "header":  # type spellings, readers, numpy: the debugger's
                mine = dict(mine, description=None, notes=None, engine=None)
                theirs = dict(theirs, description=None, notes=None, engine=None)
            assert mine == theirs, name
