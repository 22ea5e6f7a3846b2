"""Issue 8 item 8: the CLI reads text as people paste it (run as a subprocess)."""

import json

import numpy
import pytest
from scipy.spatial.transform import Rotation

from glm_oracle import glm_matrices  # noqa: F401  (the fixture)
from test_cli import run

# GDB 13.1 `print/r m` of an Eigen::Matrix4f (Eigen 3.4, Debian 12): identity, translation
# (1.5, 2, 3) -- captured here, template and base-class names as GDB prints them
GDB_RAW_EIGEN = (
    "$1 = {<Eigen::PlainObjectBase<Eigen::Matrix<float, 4, 4, 0, 4, 4> >> = {<Eigen::MatrixBase"
    "<Eigen::Matrix<float, 4, 4, 0, 4, 4> >> = {<Eigen::DenseBase<Eigen::Matrix<float, 4, 4, 0, "
    "4, 4> >> = {<Eigen::DenseCoeffsBase<Eigen::Matrix<float, 4, 4, 0, 4, 4>, 3>> = {<Eigen::"
    "DenseCoeffsBase<Eigen::Matrix<float, 4, 4, 0, 4, 4>, 1>> = {<Eigen::DenseCoeffsBase<Eigen::"
    "Matrix<float, 4, 4, 0, 4, 4>, 0>> = {<Eigen::EigenBase<Eigen::Matrix<float, 4, 4, 0, 4, 4> "
    ">> = {<No data fields>}, <No data fields>}, <No data fields>}, <No data fields>}, <No data "
    "fields>}, <No data fields>}, m_storage = {m_data = {array = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, "
    "1, 0, 1.5, 2, 3, 1}}}}, <No data fields>}\n")
# LLDB 16 `frame variable --raw m` of the same matrix, captured here
LLDB_RAW_EIGEN = ("(Eigen::Matrix4f) m = {\n  Eigen::PlainObjectBase<Eigen::Matrix<float, 4, 4, 0, 4,"
                  " 4> > = {\n    m_storage = {\n      m_data = {\n        array = {\n"
                  + "".join("          [%d] = %s\n" % (i, v) for i, v in enumerate(
                      "1 0 0 0 0 1 0 0 0 0 1 0 1.5 2 3 1".split()))
                  + "        }\n      }\n    }\n  }\n}\n")
TRANSLATED = "T=(1.5, 2, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)\n"


def _rotation_xyz_10_20_30():
    matrix = numpy.eye(4)
    matrix[:3, :3] = Rotation.from_euler("xyz", [10, 20, 30], degrees=True).as_matrix()
    matrix[:3, 3] = [1, 2, 3]
    return matrix


ROWS_SUMMARY = "T=(1, 2, 3) R[xyz]=(10°, 20°, 30°) S=(1, 1, 1)\n"


def test_numpy_repr_is_read_as_rows():
    status, out, err = run(stdin=repr(_rotation_xyz_10_20_30()))
    assert (status, out) == (0, ROWS_SUMMARY) and "read as rows" in err
    # --layout still decides when given
    assert run("--layout", "column-major", stdin=repr(_rotation_xyz_10_20_30()))[1] != ROWS_SUMMARY


def test_python_list_of_rows_is_read_as_rows():
    status, out, err = run(stdin=repr(_rotation_xyz_10_20_30().tolist()))
    assert (status, out) == (0, ROWS_SUMMARY) and "read as rows" in err


def test_eigen_stream_output_is_read_as_rows():
    # Eigen's default IOFormat for operator<<: coefficients right-aligned in columns, separated
    # by spaces, one row per line (here after std::setprecision(9))
    text = "\n".join(" ".join("%13.9g" % value for value in row)
                     for row in _rotation_xyz_10_20_30())
    status, out, err = run(stdin=text + "\n")
    assert (status, out) == (0, ROWS_SUMMARY) and "read as rows" in err


def test_braces_stay_memory_order():
    flat = _rotation_xyz_10_20_30().T.reshape(16)
    status, out, err = run(stdin="{" + ", ".join(repr(v) for v in flat) + "}")
    assert (status, out, err) == (0, ROWS_SUMMARY, "")


def test_gdb_print_raw_eigen():
    assert run(stdin=GDB_RAW_EIGEN)[:2] == (0, TRANSLATED)


def test_lldb_raw_eigen():
    assert run(stdin=LLDB_RAW_EIGEN)[:2] == (0, TRANSLATED)


@pytest.mark.parametrize("text, expected", [
    ("{0 <repeats 16 times>}", "zero matrix\n"),
    ("{1, 0 <repeats 4 times>, 1, 0 <repeats 4 times>, 1, 0, 1.5, 2, 3, 1}", TRANSLATED),
    ("{1.0f, 0.0f, 0.0f, 0.0f, 0.f, 1.f, 0, 0, 0, 0, 1.0F, 0, 15e-1f, 2.0e0F, 3, 1}", TRANSLATED),
    ("1 0 0 0 0 1 0 0 0 0 1 0 \N{MINUS SIGN}1.5 \N{MINUS SIGN}2 3 1",
     "T=(-1.5, -2, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)\n"),
])
def test_debugger_and_source_forms(text, expected):
    assert run(stdin=text)[:2] == (0, expected)


@pytest.mark.parametrize("value", ["0", "18", "-3"])
def test_precision_outside_1_to_17_is_an_error(value):
    status, out, err = run("--precision", value, *"1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1".split())
    assert status == 2 and out == "" and "precision" in err and len(err.splitlines()) == 1


def test_pasted_float_values_read_at_float32(glm_matrices):
    # glm::mat4 built by glm in float and printed with 9 significant digits, as GDB and LLDB
    # print a float
    flat = glm_matrices(["f translate 1.5 -2 3 rotate 30 0 0 1 rotate 20 0 1 0 "
                         "rotate 10 1 0 0 scale 2 3 4"])[0]
    text = ", ".join("%.9g" % value for value in flat)
    status, out, _ = run(stdin="{" + text + "}")
    assert (status, out) == (0, "T=(1.5, -2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, 4)\n")
    assert json.loads(run("--json", stdin=text)[1])["type"]["scalar"] == "float32"
    # 17 digits are a double's: read as float64, and --dtype float64 forces it
    assert json.loads(run("--json", stdin=", ".join(repr(v / 3.0) for v in flat))[1])[
        "type"]["scalar"] == "float64"
    assert json.loads(run("--json", "--dtype", "float64", stdin=text)[1])["type"][
        "scalar"] == "float64"
