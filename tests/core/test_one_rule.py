"""Rules both adapters follow, each stated once in debugger_common: the plain arrays' shapes
and LLDB's names for them, the one Unreadable, and which settings change a reading."""

import ast
import os
import re
import struct

import pytest

from debugger_common import catalog, readout
from debugger_common.settings import (READING_SETTINGS, SETTING_DOCS, SETTING_EFFECTS,
                                      Settings)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _lldb_matches(name):
    return [pattern for pattern in catalog.ARRAY_PATTERNS if re.fullmatch(pattern, name)]


def _spelled(scalar, dimensions, space=" "):
    """An array type's name as LLDB spells it: "float [4][4]" (older LLDBs: "float[4][4]")."""
    return scalar + space + "".join("[%d]" % count for count in dimensions)


@pytest.mark.parametrize("dimensions", sorted(catalog.ARRAY_SHAPES))
@pytest.mark.parametrize("scalar", ["float", "double"])
def test_every_array_shape_is_a_matrix_and_has_an_lldb_pattern(scalar, dimensions):
    matrix_type = catalog.array_type(scalar, dimensions)
    assert matrix_type.shape == catalog.ARRAY_SHAPES[dimensions]
    assert matrix_type.scalar == scalar and matrix_type.layout is None  # told by the numbers
    cells = 1
    for count in dimensions:
        cells *= count
    assert matrix_type.count == cells
    for space in (" ", ""):
        assert _lldb_matches(_spelled(scalar, dimensions, space))


@pytest.mark.parametrize("name", ["GLfloat [16]", "FLOAT [3][4]", "Real [3][3]", "f32 [4][4]",
                                  "osg::Matrixd::value_type [4][4]"])
def test_the_usual_scalar_typedefs_have_an_lldb_pattern_in_every_shape(name):
    assert _lldb_matches(name)


@pytest.mark.parametrize("name", [
    "int [16]", "char [4][4]", "unsigned char [16]", "long double [16]", "float [4]",
    "float [2][2]", "double [4][3]", "float [4][4][4]", "float [9]", "double [12]",
    # a qualified typedef'd element: only the 4x4 (osg's value_type _mat[4][4]); other
    # typedefs only the usual scalar names
    "osg::Matrixd::value_type [3][4]", "mychar [4][4]", "GLint [16]", "Real [4][3]"])
def test_no_lldb_array_pattern_takes_another_array(name):
    assert _lldb_matches(name) == []


@pytest.mark.parametrize("name", ["osg::Matrixd::value_type [4][4]", "GLfloat [4][4]",
                                  "Real[4][4]", "std::array<float, 16>",
                                  "std::__1::array<std::__1::array<double, 4>, 4>"])
def test_typedef_elements_and_std_array_have_their_patterns(name):
    assert _lldb_matches(name)


def test_the_arrays_setting_names_every_shape():
    help_text = SETTING_DOCS["arrays"][1]
    for dimensions in catalog.ARRAY_SHAPES:
        assert _spelled("", dimensions, "") in help_text


def test_other_dimensions_are_no_array_matrix():
    for dimensions in [(4,), (2, 2), (4, 3), (4, 4, 4), (9,), (12,), ()]:
        assert catalog.array_type("float", dimensions) is None
    assert catalog.array_type("int", (4, 4)) is None
    assert catalog.ARRAY_RANK == max(len(dimensions) for dimensions in catalog.ARRAY_SHAPES)


def test_a_decayed_pointer_reads_the_16_scalar_array():
    # GDB hands a convenience function float[16] as float *, double[4][4] as double (*)[4]
    assert catalog.decayed_array_dimensions(()) == (16,)
    assert catalog.decayed_array_dimensions((4,)) == (4, 4)
    for inner in [(3,), (3, 4), (4, 4), (16,), (2,)]:
        assert catalog.decayed_array_dimensions(inner) is None


def test_unreadable_carries_its_marker():
    error = readout.unreadable(64, 0x10)
    assert isinstance(error, readout.Unreadable)
    assert str(error) == "<matrix: cannot read 64 bytes at 0x10>"
    assert str(readout.Unreadable("optimized out")) == "<matrix: optimized out>"
    with pytest.raises(readout.Unreadable, match="^<matrix: incomplete type: build with"):
        raise readout.Unreadable(readout.INCOMPLETE_MESSAGE)


def _classes_and_string_checks(package):
    """(names of the classes defined, count of ``isinstance(x, str)`` calls) in a package."""
    classes, string_checks = [], 0
    directory = os.path.join(ROOT, package)
    for name in sorted(os.listdir(directory)):
        if not name.endswith(".py"):
            continue
        with open(os.path.join(directory, name), encoding="utf-8") as handle:
            tree = ast.parse(handle.read())
        for node in ast.walk(tree):
            if isinstance(node, ast.ClassDef):
                classes.append(node.name)
            elif isinstance(node, ast.Call) and getattr(node.func, "id", None) == "isinstance" \
                    and len(node.args) == 2 and getattr(node.args[1], "id", None) == "str":
                string_checks += 1
    return classes, string_checks


@pytest.mark.parametrize("package, string_checks", [("gdb_printers", 0),
                                                    ("lldb_formatters", 1)])
def test_both_adapters_use_the_one_unreadable(package, string_checks):
    """No adapter defines its own, and LLDB's readers raise it instead of returning a marker
    string in place of bytes (its one isinstance(..., str) asks about a pointer member's
    name, a catalog detail)."""
    classes, found = _classes_and_string_checks(package)
    assert "Unreadable" not in classes
    assert found == string_checks
    classes, _ = _classes_and_string_checks("debugger_common")
    assert classes.count("Unreadable") == 1


def test_every_setting_says_what_it_changes():
    assert set(SETTING_EFFECTS) == set(SETTING_DOCS)
    assert set(SETTING_EFFECTS.values()) <= {"reading", "text", "view"}
    assert READING_SETTINGS == tuple(name for name in SETTING_DOCS
                                     if SETTING_EFFECTS[name] == "reading")


def _pack(values, code="f"):
    return struct.pack("=%d%s" % (len(values), code), *values)


# (MatrixType, bytes): a rotated, translated, scaled glm-like matrix; a plain array that
# fits both layouts' tests only one way; a D3D-family perspective projection; a turn of
# 120 degrees about y (cos 120 = -0.5, sin 120 = 0.866), which reads differently in each angles
# choice
_TURNED_Y = [-0.5, 0.0, -0.866, 0.0, 0.0, 1.0, 0.0, 0.0, 0.866, 0.0, -0.5, 0.0, 0.0, 0.0, 0.0, 1.0]
_ROTATED = [0.866, 0.5, 0.0, 0.0, -1.0, 1.732, 0.0, 0.0, 0.0, 0.0, 3.0, 0.0, 1.0, 2.0, 3.0, 1.0]
_PERSPECTIVE = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, -0.5, 0.0]
SAMPLES = [
    (catalog.classify("glm::mat<4, 4, float, (glm::qualifier)0>", 64), _pack(_ROTATED)),
    (catalog.array_type("float", (16,)), _pack(_ROTATED)),
    (catalog.classify("D3DMATRIX", 64), _pack(_PERSPECTIVE)),
    (catalog.classify("glm::mat<4, 4, float, (glm::qualifier)0>", 64), _pack(_TURNED_Y)),
]
# a value other than the default for each setting
OTHER_VALUES = {"order": "zyx", "angles": "classic", "precision": "3", "ascii": "on",
                "arrays": "row-major", "depth": "gl", "debug": "on", "children": "on"}


def _readings(settings):
    found = []
    for matrix_type, data in SAMPLES:
        result = readout.decompose_data(matrix_type, data, settings)
        found.append((result, None if result is None else readout.children(result)))
    return found


def test_only_the_reading_settings_change_a_reading():
    """A cache of readings (LLDB's children) keyed by Settings.reading_key() is right: the
    other settings leave every reading as it was, and each reading setting changes one."""
    assert set(OTHER_VALUES) == set(SETTING_DOCS)
    default = Settings()
    before = _readings(default)
    for name, value in OTHER_VALUES.items():
        changed = Settings()
        changed.set(name, value)
        if name in READING_SETTINGS:
            assert changed.reading_key() != default.reading_key(), name
            assert _readings(changed) != before, name
        else:
            assert changed.reading_key() == default.reading_key(), name
            assert _readings(changed) == before, name
