"""The debugger-neutral glue, tested without a debugger: the catalog's name parsing, the
command parsers' errors, quantity's NaN paths, Settings and the error markers.

The names are spelled as GDB and LLDB print them (tests/fixtures build the same types): an
Eigen dimension as "(Eigen::X)4" or "4U", glm's qualifier as "(glm::qualifier)0"; Unreal's
FMatrix holds float in UE4 (64 bytes) and double in UE5 (128 bytes).
"""

import math
import struct

import pytest

from debugger_common import catalog, commands, readout
from debugger_common.settings import SETTING_DOCS, Settings


@pytest.mark.parametrize("name, size, expected", [
    ("glm::mat<4, 4, float, (glm::qualifier)0>", 64, ("glm", "float", (4, 4), "column-major")),
    ("Eigen::Matrix<float, 4, 4, 0, 4, 4>", 64, ("eigen", "float", (4, 4), "column-major")),
    # Options bit 0 is Eigen::RowMajor
    ("Eigen::Matrix<double, (Eigen::X)4, 4, 1, 4, 4>", 128,
     ("eigen", "double", (4, 4), "row-major")),
    ("Eigen::Matrix<float, 4U, 4U, 0, 4, 4>", 64, ("eigen", "float", (4, 4), "column-major")),
    # Mode 2 is Eigen::Affine (4x4 stored), 0x12 Eigen::AffineCompact (3x4 stored)
    ("Eigen::Transform<double, 3, 2, 0>", 128, ("eigen", "double", (4, 4), "column-major")),
    ("Eigen::Transform<float, 3, 18, 0>", 48, ("eigen", "float", (3, 4), "column-major")),
    ("FMatrix", 64, ("unreal", "float", (4, 4), "column-major")),
    ("FMatrix", 128, ("unreal", "double", (4, 4), "column-major")),
])
def test_catalog_names_as_the_debuggers_spell_them(name, size, expected):
    found = catalog.classify(name, size)
    assert (found.family, found.scalar, found.shape, found.layout) == expected


@pytest.mark.parametrize("name", ["Foo", "glm::mat<4, 4, int, (glm::qualifier)0>",
                                  "Eigen::Matrix<float, 2, 2, 0, 2, 2>", "glm::mat<", "", None,
                                  ["glm::mat4"], "Eigen::Matrix<float, X, 4, 0, 4, 4>"])
def test_catalog_never_raises_and_knows_what_is_no_matrix(name):
    assert catalog.classify(name) is None


@pytest.mark.parametrize("text, message", [
    ("", "usage: matrix EXPR"),
    ("m --order abc", "abc"),
    ("m --layout sideways", "sideways"),
    ("m --depth sideways", "sideways"),  # gl, d3d (and aliases: vulkan, directx...)
    ("--frobnicate m", "unknown option --frobnicate"),
])
def test_matrix_command_errors_are_one_line(text, message):
    with pytest.raises(commands.UsageError) as raised:
        commands.parse_matrix_command(text)
    assert message in str(raised.value) and "\n" not in str(raised.value)


def test_matrix_command_options():
    assert commands.parse_matrix_command("nodes[2].local --order zyx --depth d3d") == (
        "nodes[2].local", {"order": "zyx", "angles": None, "layout": None, "depth": "d3d"},
        False)
    assert commands.parse_matrix_command("m --json --order zyx")[::2] == ("m", True)
    assert commands.parse_matrix_command("m --angles=classic")[1]["angles"] == "classic"
    with pytest.raises(commands.UsageError, match="angles must be one of"):
        commands.parse_matrix_command("m --angles largest")


@pytest.mark.parametrize("text, message", [
    ("", "usage: matrix register"),
    ("^Foo$ --scalar half", "half"),
    ("^Foo$ --offset -4", "offset must be >= 0"),
    ("^Foo$ --bogus 1", "unknown option '--bogus'"),
    ("^Foo$ --offset", "needs a value"),
])
def test_register_command_errors_are_one_line(text, message):
    try:
        with pytest.raises(commands.UsageError) as raised:
            commands.register_command(text)
    finally:
        catalog.clear_user_types()
    assert message in str(raised.value) and "\n" not in str(raised.value)


_GLM = catalog.classify("glm::mat<4, 4, float, (glm::qualifier)0>")


def _bytes(values):
    return struct.pack("=16f", *values)


def test_quantity_of_an_affine_matrix():
    # glm::translate(1, 2, 3) * glm::scale(2, 3, 4), column-major
    data = _bytes([2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1])
    assert readout.quantity(_GLM, data, "translation", 2) == 3.0
    assert readout.quantity(_GLM, data, "scale", 1) == 3.0
    assert readout.quantity(_GLM, data, "determinant") == 24.0
    assert readout.quantity(_GLM, data, "finite") == 1.0


def test_quantity_is_nan_where_there_is_no_such_part():
    nan_matrix = _bytes([math.nan] + [0.0] * 15)
    assert readout.quantity(_GLM, nan_matrix, "finite") == 0.0
    assert math.isnan(readout.quantity(_GLM, nan_matrix, "translation", 0))
    # glm::perspective(90°, 1, 1, 3): no translation, rotation or scale to report
    perspective = _bytes([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, -1, 0, 0, -3, 0])
    assert math.isnan(readout.quantity(_GLM, perspective, "rotation", 0))
    too_short = b"\0" * 10
    assert readout.quantity(_GLM, too_short, "finite") == 0.0
    assert math.isnan(readout.quantity(_GLM, too_short, "scale", 0))


@pytest.mark.parametrize("name, index", [("bogus", 0), ("translation", 3), ("scale", -1)])
def test_quantity_refuses_a_bad_name_or_index(name, index):
    with pytest.raises(ValueError):
        readout.quantity(_GLM, _bytes([1.0] * 16), name, index)


def test_settings_parse_check_and_reset():
    settings = Settings()
    assert settings.set("precision", "3") == 3
    assert settings.show("ascii") == "off"
    assert settings.set("ascii", "on") is True and settings.show("ascii") == "on"
    for name, bad in (("precision", "many"), ("order", "xyzw"), ("bogus", "1")):
        with pytest.raises(ValueError):
            settings.set(name, bad)
    with pytest.raises(ValueError):
        settings.show("bogus")
    settings.reset()
    assert {name: getattr(settings, name) for name in SETTING_DOCS} == \
        {name: default for name, (default, _) in SETTING_DOCS.items()}


def test_error_markers_say_what_happened_or_what_it_was():
    assert readout.error_marker(ValueError("68 bytes where 128 are needed")) == \
        "<matrix: 68 bytes where 128 are needed>"
    assert readout.error_marker(ZeroDivisionError()) == "<matrix: ZeroDivisionError>"


def test_debug_writes_the_swallowed_traceback_to_stderr(capsys):
    settings = Settings()

    def failing():
        raise RuntimeError("a bug in the printers")

    try:
        failing()
    except RuntimeError as error:
        assert readout.error_marker(error, settings) == "<matrix: a bug in the printers>"
        assert capsys.readouterr().err == ""  # silence for users
        settings.set("debug", "on")
        assert readout.error_marker(error, settings) == "<matrix: a bug in the printers>"
    trail = capsys.readouterr().err
    assert trail.startswith("matrix debug: Traceback")
    assert "in failing" in trail and "RuntimeError: a bug in the printers" in trail


def test_parsing_a_register_command_registers_nothing():
    before = catalog.REGISTRATIONS.generation
    arguments = commands.parse_register_command("matrix register ^OnlyParsed$ --shape 3x3 "
                                                "--stride 16 --override-catalog")
    assert arguments["pattern"] == "^OnlyParsed$" and arguments["shape"] == (3, 3)
    assert arguments["stride"] == 16 and arguments["overrides"] is True
    assert catalog.REGISTRATIONS.generation == before and catalog.classify("OnlyParsed") is None
    matrix_type = commands.register_command("register ^OnlyParsed$ --shape 3x3 --stride 16")
    try:
        assert catalog.classify("OnlyParsed") == matrix_type and catalog.REGISTRATIONS.generation > before
    finally:
        catalog.unregister_user_type("^OnlyParsed$")
