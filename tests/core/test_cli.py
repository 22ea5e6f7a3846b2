"""Issue 2 item 4: ``python -m matrix_decompose``, run as a subprocess."""

import json
import os
import subprocess
import sys

import pytest

from builders import affine, column_major, euler_rotation, rotation_about, row_major

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WORLD = affine((1.0, 2.0, 3.0), rotation_about("z", 30.0), (2.0, 3.0, 4.0))
WORLD_SUMMARY = "T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4)"
MIRROR = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1]


def run(*args, stdin=None):
    completed = subprocess.run([sys.executable, "-m", "matrix_decompose", *map(str, args)],
                               input=stdin, capture_output=True, text=True, cwd=ROOT,
                               encoding="utf-8", env=dict(os.environ, PYTHONIOENCODING="utf-8"))
    return completed.returncode, completed.stdout, completed.stderr


def numbers(flat):
    return ["%r" % v for v in flat]


def test_arguments():
    status, out, err = run(*numbers(column_major(WORLD)))
    assert (status, out, err) == (0, WORLD_SUMMARY + "\n", "")


def test_angles_option_and_the_report_lists_both_triples():
    # glm::rotate(120 degrees, Y): built as (0, 120, 0); its twin (180, 60, 180)
    turned = numbers(column_major(affine(rotation=rotation_about("y", 120.0))))
    assert run(*turned)[1] == "T=(0, 0, 0) R[xyz]=(0°, 120°, 0°) S=(1, 1, 1)\n"
    assert run("--angles", "classic", *turned)[1] == \
        "T=(0, 0, 0) R[xyz]=(180°, 60°, 180°) S=(1, 1, 1)\n"
    report = run("--report", *turned)[1]
    assert "  rotation:    xyz (0°, 120°, 0°)\n" in report
    assert "  or:          xyz (180°, 60°, 180°) (the same rotation)\n" in report
    assert "  or:          xyz (0°, 120°, 0°)" in run("--report", "--angles=classic", *turned)[1]
    status, _, err = run("--angles", "largest", *turned)
    assert status == 2 and "largest" in err


def test_negative_numbers_as_arguments_are_numbers_not_options():
    status, out, _ = run(*MIRROR)
    assert status == 0 and out == "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, -1) mirrored\n"


def test_stdin():
    status, out, _ = run(stdin=" ".join(numbers(column_major(WORLD))) + "\n")
    assert status == 0 and out == WORLD_SUMMARY + "\n"


def test_pasted_flat_braces_on_stdin_and_as_arguments():
    pasted = "{" + ", ".join(str(v) for v in MIRROR) + "}"
    expected = "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, -1) mirrored\n"
    assert run(stdin=pasted)[:2] == (0, expected)
    # pasted unquoted into a shell: the words are "{1,", "0,", ..., "-1,", ..., "1}"
    assert run(*pasted.split(" "))[:2] == (0, expected)
    assert run(pasted)[:2] == (0, expected)


def test_pasted_nested_braces():
    flat = column_major(WORLD)
    nested = "{" + ", ".join("{" + ",".join(repr(v) for v in flat[i:i + 4]) + "}"
                             for i in range(0, 16, 4)) + "}"
    assert nested.startswith("{{")
    assert run(stdin=nested)[:2] == (0, WORLD_SUMMARY + "\n")
    assert run(*nested.split(" "))[:2] == (0, WORLD_SUMMARY + "\n")


def _gdb_glm(flat):
    # GDB 13.1 `print m` of a glm::mat4 without printers (each value three times: x, r, s)
    names = (("x", "r", "s"), ("y", "g", "t"), ("z", "b", "p"), ("w", "a", "q"))

    def text(value):
        if value != value:
            return "nan(0x400000)"
        return "%g" % value

    columns = []
    for c in range(4):
        members = []
        for r in range(4):
            value = text(flat[c * 4 + r])
            members.append("{" + ", ".join("%s = %s" % (n, value) for n in names[r]) + "}")
        columns.append("{" + ", ".join(members) + "}")
    return "{value = {" + ", ".join(columns) + "}}"


def test_gdb_raw_glm_union_form():
    # the shape is copied from GDB 13.1 printing glm::mat4 (libglm-dev 0.9.9.8) on Debian 12
    flat = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, -2.5, 3, 1]
    pasted = _gdb_glm(flat)
    assert pasted.startswith("{value = {{{x = 1, r = 1, s = 1}, {y = 0, g = 0, t = 0}")
    assert run(stdin=pasted)[:2] == (0, "T=(1, -2.5, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)\n")


def test_gdb_raw_glm_with_nan_reads_non_finite():
    # GDB prints a float NaN as nan(0x400000): that is a number, not malformed input
    flat = [1, 0, 0, 0, 0, 1, float("nan"), 0, 0, 0, 1, 0, 1, -2.5, 3, 1]
    status, out, err = run(stdin=_gdb_glm(flat))
    assert (status, out, err) == (0, "non-finite: nan at [6] (row 2, column 1)\n", "")
    status, out, _ = run(stdin="{1, 0, 0, 0, 0, 1, -nan(0x400000), 0, 0, 0, 1, 0, 0, 0, 0, 1}")
    assert status == 0 and out.startswith("non-finite: nan at [6]")


def test_json_is_the_debuggers_document():
    status, out, _ = run("--json", *numbers(column_major(WORLD)))
    assert status == 0 and out.count("\n") == 1
    data = json.loads(out)
    assert data["kind"] == "affine" and data["summary"] == WORLD_SUMMARY
    assert data["translation"] == [1.0, 2.0, 3.0]
    assert data["rotation"]["order"] == "xyz"
    assert abs(data["rotation"]["euler"][2] - 30.0) < 1e-12
    assert data["type"] == {"name": None, "kind": "matrix", "layout": "column-major",
                            "scalar": "float64", "read_as": "float64", "shape": [4, 4],
                            "layout_assumed": False}
    jsonschema = pytest.importorskip("jsonschema", reason="jsonschema not installed "
                                     "(scripts/install-deps.sh --test installs it)")
    with open(os.path.join(ROOT, "schema", "matrix-reading.schema.json")) as handle:
        jsonschema.validate(data, json.load(handle))


def test_layout_option():
    flat = numbers(row_major(WORLD))
    assert run("--layout", "row-major", *flat)[:2] == (0, WORLD_SUMMARY + "\n")
    assert run("--layout=row-major", *flat)[:2] == (0, WORLD_SUMMARY + "\n")
    assert run(*flat)[1].startswith("projective")  # read as column-major it is not affine


def test_order_option():
    flat = numbers(column_major(affine(rotation=euler_rotation("ZYX", (10.0, 20.0, 30.0)))))
    assert run("--order", "ZYX", *flat)[1] == "T=(0, 0, 0) R[ZYX]=(10°, 20°, 30°) S=(1, 1, 1)\n"


def test_dtype_float32_option():
    import struct
    flat = struct.unpack("16f", struct.pack("16f", *column_major(WORLD)))
    assert run("--dtype", "float32", *numbers(flat))[:2] == (0, WORLD_SUMMARY + "\n")


def test_ascii_and_precision_options():
    flat = numbers(column_major(affine((1.0 / 3.0, 0.0, 0.0), rotation_about("z", 30.0))))
    status, out, _ = run("--ascii", "--precision", "3", *flat)
    assert (status, out) == (0, "T=(0.333, 0, 0) R[xyz]=(0deg, 0deg, 30deg) S=(1, 1, 1)\n")


@pytest.mark.parametrize("args, stdin", [
    (["1", "0", "0"], None),                                  # too few
    ([str(v) for v in range(17)], None),                      # too many
    (["1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1x"], None),
    ([], "{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, one}"),  # not a number
    ([], ""),                                                  # nothing at all
    (["--layout", "diagonal"] + [str(v) for v in MIRROR], None),
    (["--order", "xxy"] + [str(v) for v in MIRROR], None),
    (["--dtype", "float16"] + [str(v) for v in MIRROR], None),  # argparse's own error
    (["--no-such-option"] + [str(v) for v in MIRROR], None),
])
def test_malformed_input_is_one_line_on_stderr_and_exit_2(args, stdin):
    status, out, err = run(*args, stdin=stdin)
    assert status == 2
    assert out == ""
    assert err.count("\n") == 1 and err.strip()
    assert "Traceback" not in err


def test_depth_auto_reads_pasted_numbers_with_opengl_depth():
    # glm::perspective(60°, 1.5, 0.1, 100), column-major; cited formula: glm's perspectiveRH_NO
    import math
    f = 1 / math.tan(math.radians(30))
    near, far = 0.1, 100.0
    numbers = [f / 1.5, 0, 0, 0, 0, f, 0, 0, 0, 0, -(far + near) / (far - near), -1,
               0, 0, -2 * far * near / (far - near), 0]
    run = subprocess.run([sys.executable, "-m", "matrix_decompose", "--depth", "auto"]
                         + [repr(v) for v in numbers], capture_output=True, text=True,
                         cwd=ROOT, timeout=60)
    assert run.returncode == 0, run.stderr
    assert "near=0.1 far=100" in run.stdout


def test_numbers_pasted_with_six_digits_read_as_float32_unless_told():
    """README, known limits: 6-digit numbers are the tool's float32 guess, where their
    rounding is below what the digits rule prints; as float64 it shows."""
    pasted = ["%.6g" % value for value in
              column_major(affine((1, 2, 3), euler_rotation("xyz", (10, 20, 30))))]
    assert run(*pasted)[1].strip() == "T=(1, 2, 3) R[xyz]=(10°, 20°, 30°) S=(1, 1, 1)"
    as_double = run("--dtype", "float64", *pasted)[1].strip()
    assert as_double == "T=(1, 2, 3) R[xyz]=(9.99999°, 20°, 30°) S=(1, 1, 1)"
    # its shear of 8e-07 is below the float64 summary's floor: the report has it
    assert "  shear:       (-7.94436e-07, -1.51142e-07, 1.26613e-07) (xy, xz, yz)" in \
        run("--dtype", "float64", "--report", *pasted)[1].splitlines()
