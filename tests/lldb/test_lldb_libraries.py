"""Every library's own types, from its real headers, in LLDB 16: `frame variable` of each
value, inside a struct, through a pointer and in a std::vector; and the types whose body
clang's default debug info leaves out, read by the catalog's layout."""

import re

import pytest

import lldb_harness
from lldb_harness import support, value_line

import libraries  # noqa: E402 (lldb_harness puts tests/ on sys.path)

# clang drops the bodies of classes whose key function lives in the library unless told
# not to (measured: osg::Matrixf, sf::Transform, QMatrix3x3)
STANDALONE = ("-g", "-O0", "-fstandalone-debug")


def _library(name, flags=STANDALONE):
    absent = libraries.missing(name)
    if absent:
        pytest.skip("%s headers not installed (apt-get install %s)" % (name, " ".join(absent)))
    if not support.have("clang++"):
        pytest.skip("clang++ not installed")
    return libraries.build(name, "clang++", flags)


@pytest.fixture(scope="module", params=sorted(libraries.LIBRARIES))
def library(request):
    return request.param, _library(request.param)


# typedef'd arrays the fixtures show (cglm's mat4, ODE's dMatrix4): their line shows LLDB's own
# children after the summary, as plain float[16] do
ARRAY_TYPEDEFS = ("(mat4)", "(dMatrix4)", "(std::array<")


def _shown(line):
    """``name = summary`` of a value line; arrays keep their own children after the summary,
    so their line ends in " {"; LLDB writes a reference's address before its summary (VTK's
    matrices, vtkObjects, are held by reference)."""
    text = value_line(line)
    array = line.startswith(ARRAY_TYPEDEFS) or line.split(")")[0].endswith("]")
    if line.split(")")[0].endswith("&"):
        text = re.sub(r" = 0x[0-9a-f]+ ", " = ", text, count=1)
    return text[:-2] if array and text.endswith(" {") else text


def test_every_value_shows_its_summary(library):
    name, program = library
    expected = libraries.expectations(name)
    commands = ["frame variable " + variable for variable, _ in expected]
    run = lldb_harness.run(program, commands)
    run.assert_clean()
    shown = [_shown(run.first(command)) for command in commands]
    assert shown == ["%s = %s" % pair for pair in expected]


def test_inside_a_struct_through_a_pointer_and_in_a_vector(library):
    name, program = library
    variable, first = libraries.expectations(name)[0]
    commands = ["frame variable inside", "frame variable *through"]
    listed = libraries.has_variable(name, "listed")
    if listed:
        commands.append("frame variable listed")
    run = lldb_harness.run(program, commands)
    run.assert_clean()
    inside = run.output("frame variable inside")
    if len(inside) == 1:  # members that show a summary alone: LLDB writes the struct on one line
        assert inside[0].endswith(" inside = (value = %s, id = 7)" % first), inside
    else:  # a plain array goes on with its own numbers
        assert inside[1] == "  value = %s {" % first
        assert inside[-2:] == ["  id = 7", "}"]
    assert _shown(run.first("frame variable *through")) == "*through = " + first
    if listed:
        assert run.output("frame variable listed")[1:3] == ["  [0] = " + first,
                                                            "  [1] = " + first]


INCOMPLETE = "<matrix: incomplete type: build with -fstandalone-debug>"
CATALOG_LAYOUT = " (layout from the catalog)"


@pytest.mark.parametrize("name, variable", [("osg", "fworld"), ("2d", "sprite"),
                                            ("qt", "basis"), ("qt6", "basis")])
def test_a_type_without_its_body_reads_by_the_catalogs_layout(name, variable):
    """clang's default debug info declares osg::Matrixf, sf::Transform and QMatrix3x3 (Qt 5
    and 6) without their bodies; their libraries fix their layouts, so they read at their addresses, and
    the summary says whose layout it took."""
    program = _library(name, ("-g", "-O0"))
    size = "script print(lldb.frame.FindVariable('%s').GetByteSize())" % variable
    many = [] if name == "2d" else ["matrix scan &%s --count 1" % variable]  # matrices only
    run = lldb_harness.run(program, [size, "frame variable " + variable,
                                     "matrix " + variable] + many)
    run.assert_clean()
    assert run.first(size) == "0"  # the debug info has the type by name only
    expected = dict(libraries.expectations(name))[variable]
    assert value_line(run.first("frame variable " + variable)) == "%s = %s%s" % (
        variable, expected, CATALOG_LAYOUT)
    assert any(line.startswith("  layout:      from the catalog (")
               for line in run.output("matrix " + variable))
    for command in many:
        assert "1 elements of " in run.first(command)
        assert "layout from the catalog" in run.first(command)


@pytest.fixture(scope="module")
def declared_types():
    absent = libraries.missing_declared()
    if absent:
        pytest.skip("headers not installed (apt-get install %s)" % " ".join(absent))
    if not support.have("clang++"):
        pytest.skip("clang++ not installed")
    return libraries.build_declared("clang++")


def _pointed(line):
    """``name = summary`` of a pointer's line ``(T *) name = 0x... summary``."""
    return re.sub(r" = 0x[0-9a-f]+ ", " = ", value_line(line), count=1)


def test_pointed_to_types_the_debug_info_declares_read_by_the_catalogs_layout(declared_types):
    """glm, Eigen and Qt values built by a library without debug info, held by pointers in a
    program whose debug info only declares their types (LLDB cannot dereference them: the
    pointer's summary is the value's): each reads by the catalog's layout; glm's quaternion
    and Eigen's AngleAxis, whose layouts the catalog does not fix, keep the marker; a
    pointer to unreadable memory says so."""
    expected = support.expectations(libraries.DECLARED_SOURCE) + [
        ("rotation", INCOMPLETE), ("eigen_axis_angle", INCOMPLETE),
        ("dangling", "<matrix: cannot read 64 bytes at 0x10>")]
    commands = ["frame variable " + name for name, _ in expected]
    run = lldb_harness.run(declared_types, commands)
    run.assert_clean()
    assert [_pointed(run.first(command)) for command in commands] == \
        ["%s = %s" % pair for pair in expected]


def test_scan_and_diff_take_the_catalogs_size(declared_types):
    """matrix scan over a pointer to a declared type steps by the catalog's size (64 bytes
    for glm::mat4), not 0; matrix diff reads the same bytes and says so."""
    scan, difference = "matrix scan poses --count 3 --list all", "matrix diff pose moved"
    run = lldb_harness.run(declared_types, [scan, difference, "matrix *pose"])
    run.assert_clean()
    lines = run.output(scan)
    assert lines[0].startswith("matrix scan poses: 3 elements of glm::mat4 (float32, "
                               "column-major, layout from the catalog)"), lines
    # the library's three: the pose, the identity, the pose moved by (1, 0, 0)
    assert lines[lines.index("--list all (3):") + 1:][:3] == [
        "  [0] T=(1, 2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, 4)",
        "  [1] T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)",
        "  [2] T=(2, 2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, 4)"]
    lines = run.output(difference)
    assert "  moved*pose^-1 (parent frame): T=(1, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)" in lines
    assert [line for line in lines if line.startswith("  layout:")] == [
        "  layout:      %s: from the catalog (64 bytes): the debug info has the type's name only"
        % name for name in ("pose", "moved")]
    # LLDB refuses to dereference a pointer to a type it has by name only: `matrix *p` reads
    # through p
    assert "  summary:     T=(1, 2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, 4)" in \
        run.output("matrix *pose")


CHILDREN = ("script v = lldb.frame.FindVariable('turn'); print([(v.GetChildAtIndex(i).GetName(), "
            "[v.GetChildAtIndex(i).GetChildAtIndex(j).GetValue() for j in "
            "range(v.GetChildAtIndex(i).GetNumChildren())]) for i in range(v.GetNumChildren())])")


def test_a_quaternion_expands_into_its_parts_and_has_a_report():
    program = _library("bullet")
    # the parts IDE views show (on the command line only with children on)
    run = lldb_harness.run(program, [CHILDREN, "matrix turn"], before=["matrix set children on"])
    run.assert_clean()
    parts = dict(eval(run.first(CHILDREN)))  # a Python literal LLDB's script printed
    assert parts["rotation"] == ["10", "20", "30"]
    assert parts["norm"] == ["1"]
    assert [float(v) for v in parts["quaternion"]] == pytest.approx(
        [0.951549, 0.0381346, 0.189308, 0.239298], abs=1e-6)
    report = run.output("matrix turn")
    assert report[0] == "quaternion (float32)"
    assert "  summary:     R[xyz]=(10°, 20°, 30°)" in report


def test_registered_user_types_of_every_kind():
    if libraries.missing("layouts"):
        pytest.skip("glm headers not installed (apt-get install libglm-dev)")
    program = support.build("user_kinds.cpp", "clang++")
    expected = support.expectations("user_kinds.cpp")
    commands = ["frame variable " + name for name, _ in expected]
    run = lldb_harness.run(program, commands, before=libraries.USER_KINDS)
    run.assert_clean()
    assert [value_line(run.first(command)) for command in commands] == \
        ["%s = %s" % pair for pair in expected]


def test_a_2d_array_of_a_typedef_reads_as_an_array():
    program = _library("osg")
    run = lldb_harness.run(program, ["frame variable world._mat"])
    run.assert_clean()
    first = dict(libraries.expectations("osg"))["world"]
    assert run.first("frame variable world._mat") == \
        "(osg::Matrixd::value_type[4][4]) world._mat = %s {" % first


def test_a_quaternion_reads_in_the_order_set():
    program = _library("qt")
    # QQuaternion::fromEulerAngles(pitch 10, yaw 20, roll 30) turns about z, x, then y
    run = lldb_harness.run(program, ["matrix set order YXZ", "frame variable euler"])
    run.assert_clean()
    assert value_line(run.first("frame variable euler")) == "euler = R[YXZ]=(20°, 10°, 30°)"


def test_a_registration_matches_a_typedef_name():
    """ODE fixes no layout for dMatrix4 (a dReal[16]): registering the typedef's name gives
    it one, where the array's numbers fit both; a typedef the catalog reads keeps its reading
    (dMatrix3) unless the registration overrides it."""
    program = _library("ode")
    expected = dict(libraries.expectations("ode"))
    commands = ["frame variable turned", "frame variable placed", "frame variable basis"]
    run = lldb_harness.run(program, [
        "matrix register ^dMatrix4$ --layout row-major --scalar double",
        "matrix register ^dMatrix3$ --shape 3x3 --scalar double"] + commands)
    run.assert_clean()
    # spin turns 30 degrees about z; ODE names the 4x4's elements row by row (dM4E_XO: row x,
    # the origin's column)
    assert [_shown(run.first(command)) for command in commands] == [
        "turned = T=(0, 0, 0) R[xyz]=(0°, 0°, 30°) S=(1, 1, 1)",
        "placed = " + expected["placed"], "basis = " + expected["basis"]]


def test_a_vtk_transform_reads_through_its_matrix_once_updated():
    """vtkTransform has no entry: its Matrix is a cache that Update() refreshes, so before
    it, after RotateZ(30), it still holds the identity (what the README says to do)."""
    program = _library("vtk")
    matrix = "frame variable *pending->Matrix"
    run = lldb_harness.run(program, [matrix, "expr pending->Update()", matrix])
    run.assert_clean()
    assert [value_line(run.first(matrix, occurrence)) for occurrence in (0, 1)] == [
        "*pending->Matrix = T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)",
        "*pending->Matrix = T=(0, 0, 0) R[xyz]=(0°, 0°, 30°) S=(1, 1, 1)"]


def test_matrix_scan_reads_typedefd_arrays_by_their_name():
    """A pointer to a dMatrix3 and an array of them: the element type keeps its typedef's
    name, which says how the dReal[12] reads."""
    program = _library("ode")
    commands = ["matrix scan through --count 1", "matrix scan rotations"]
    run = lldb_harness.run(program, commands)
    run.assert_clean()
    through, rotations = (run.output(command) for command in commands)
    # (", numpy N" follows where the debugger's Python has numpy: LLDB 23's)
    assert through[0].split(", numpy")[0] == \
        "matrix scan through: 1 elements of dMatrix3 (float64, row-major)"
    assert "  rotation[xyz]  min (10°, 20°, 30°)  max (10°, 20°, 30°)" in through
    assert rotations[0].split(", numpy")[0] == \
        "matrix scan rotations: 2 elements of dMatrix3 (float64, row-major)"
    assert "  rotation[xyz]  min (0°, 0°, 30°)  max (10°, 20°, 30°)" in rotations


# values whose shape or type lives in the value and is no transform's (tests/fixtures)
RUN_TIME_LOOK_ALIKES = {"eigen": ["vector3", "empty"],
                        "opencv": ["plain_wide", "plain_bytes", "plain_color", "plain_empty"]}


@pytest.mark.parametrize("name", sorted(RUN_TIME_LOOK_ALIKES))
def test_a_run_time_shape_that_is_no_transform_keeps_lldbs_output(name):
    program = _library(name)
    commands = ["frame variable " + variable for variable in RUN_TIME_LOOK_ALIKES[name]]
    loaded = lldb_harness.run(program, commands)
    bare = lldb_harness.run(program, commands, load=False)
    loaded.assert_clean()
    for command in commands:
        assert loaded.output(command) == bare.output(command), command


@pytest.mark.parametrize("name, variable", [("raylib", "rotation"), ("apple", "layer_turn")])
def test_the_raylib_and_apple_switches_turn_their_entries_off(name, variable):
    """A pure rotation, which fits both layouts, reads without an assumption (the entry
    knows the layout); with the family off it shows as LLDB shows it."""
    program = _library(name)
    wanted = dict(libraries.expectations(name))[variable]
    command = "frame variable " + variable
    run = lldb_harness.run(program, [command, "matrix disable " + name, command])
    bare = lldb_harness.run(program, [command], load=False)
    run.assert_clean()
    assert value_line(run.first(command)) == "%s = %s" % (variable, wanted)
    assert "assumed" not in wanted
    assert run.output(command, 1) == bare.output(command)
