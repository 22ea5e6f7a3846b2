"""Every library's own types, from its real headers, in both GDBs: `print` of each value,
inside a struct, through a pointer and in a std::vector."""

import pytest

from gdb_harness import NO_TRACEBACK, STOP, history, printed, run

import libraries  # noqa: E402 (gdb_harness puts tests/ on sys.path)


@pytest.fixture(scope="module", params=sorted(libraries.LIBRARIES))
def library(request):
    name = request.param
    absent = libraries.missing(name)
    if absent:
        pytest.skip("%s headers not installed (apt-get install %s)" % (name, " ".join(absent)))
    return name, libraries.build(name, "g++")


def test_every_value_prints_its_summary(gdb, library):
    name, program = library
    expected = libraries.expectations(name)
    names = [variable for variable, _ in expected]
    shown, errors, _ = printed(gdb, program, names)
    assert list(zip(names, shown)) == expected
    assert not NO_TRACEBACK.search(errors)


def test_inside_a_struct_through_a_pointer_and_in_a_vector(gdb, library):
    name, program = library
    first = libraries.expectations(name)[0][1]
    expressions = ["inside", "*through"]
    wanted = ["{value = %s, id = 7}" % first, first]
    if libraries.has_variable(name, "listed"):
        expressions.append("listed")
        wanted.append("std::vector of length 2, capacity 2 = {%s, %s}" % (first, first))
    shown, errors, _ = printed(gdb, program, expressions)
    assert shown == wanted
    assert not NO_TRACEBACK.search(errors)


def test_the_depth_setting_overrides_the_family_default(gdb):
    if libraries.missing("layouts"):
        pytest.skip("glm headers not installed (apt-get install libglm-dev)")
    program = libraries.build("layouts", "g++")
    shown, errors, _ = printed(gdb, program, ["d3d_projection", "d3d_projection"],
                               prelude=["set matrix depth gl"])
    assert shown[0].endswith("(left-handed, OpenGL depth [-1, 1] assumed)")
    assert "near=0.1 " not in shown[0]  # read as GL depth, the numbers say something else
    for options, wanted, unwanted in (("--depth gl", "OpenGL depth", "Direct3D/Vulkan depth"),
                                      ("", "Direct3D/Vulkan depth", "OpenGL depth")):
        report = "\n".join(run(gdb, program, STOP + ["matrix d3d_projection " + options])[0])
        assert wanted in report and unwanted not in report


def test_the_matrix_command_reports_a_quaternion_and_a_2d_transform(gdb):
    if libraries.missing("2d") or libraries.missing("eigen"):
        pytest.skip("SFML, cairo, Box2D or Eigen headers not installed (apt-get install "
                    "libsfml-dev libcairo2-dev libbox2d-dev libeigen3-dev)")
    lines, errors = run(gdb, libraries.build("eigen", "g++"), STOP + ["matrix doubled"])
    assert "quaternion (float64)" in lines
    assert "  norm:        3 (not unit: normalised)" in lines
    lines, errors = run(gdb, libraries.build("2d", "g++"), STOP + ["matrix user"])
    assert "2D transform (float64)" in lines
    assert "  summary:     T=(5, 6) R=30° S=(2, 3)" in lines
    assert not NO_TRACEBACK.search(errors)


def test_registered_user_types_of_every_kind(gdb):
    if libraries.missing("layouts"):
        pytest.skip("glm headers not installed (apt-get install libglm-dev)")
    program = libraries.support.build("user_kinds.cpp")
    expected = libraries.support.expectations("user_kinds.cpp")
    shown, errors, _ = printed(gdb, program, [name for name, _ in expected],
                               before=libraries.USER_KINDS)
    assert list(zip([name for name, _ in expected], shown)) == expected
    assert not NO_TRACEBACK.search(errors)


def test_quaternions_and_2d_transforms_expand_where_children_show(gdb):
    if libraries.missing("qt"):
        pytest.skip("Qt headers not installed (apt-get install qtbase5-dev)")
    shown, errors, _ = printed(gdb, libraries.build("qt", "g++"), ["rotation", "planar"],
                               prelude=["set matrix children on"])
    assert shown == [
        "R[xyz]=(10°, 20°, 30°) = {rotation = (10°, 20°, 30°), quaternion = (0.951549, "
        "0.0381346, 0.189308, 0.239298), axis = (0.124015, 0.615638, 0.77821), "
        "angle = (35.8171°), norm = (1)}",
        "T=(5, 6) R=30° S=(2, 3) = {translation = (5, 6), rotation = (30°), scale = (2, 3), "
        "shear = (0), row0 = (1.73205, -1.5, 5), row1 = (1, 2.59808, 6), row2 = (0, 0, 1)}"]
    assert not NO_TRACEBACK.search(errors)


def test_a_3x3_array_whose_two_readings_differ_keeps_gdbs_output(gdb):
    if libraries.missing("layouts"):
        pytest.skip("glm headers not installed (apt-get install libglm-dev)")
    program = libraries.build("layouts", "g++")
    loaded, _, _ = printed(gdb, program, ["ambiguous", "counting"])
    bare, _, _ = printed(gdb, program, ["ambiguous", "counting"], load=False)
    assert loaded == bare
    assert loaded[0].startswith("{{0.813797")


def test_a_quaternion_reads_in_the_order_set(gdb):
    if libraries.missing("qt"):
        pytest.skip("Qt headers not installed (apt-get install qtbase5-dev)")
    # QQuaternion::fromEulerAngles(pitch 10, yaw 20, roll 30) turns about z, x, then y
    shown, errors, _ = printed(gdb, libraries.build("qt", "g++"), ["euler"],
                               prelude=["set matrix order YXZ"])
    assert shown == ["R[YXZ]=(20°, 10°, 30°)"]


CATALOG_LAYOUT = " (layout from the catalog)"
CLANG_MARKER = "<matrix: incomplete type: build with -fstandalone-debug>"


@pytest.mark.parametrize("name, variable", [("osg", "fworld"), ("2d", "sprite"),
                                            ("qt", "basis"), ("qt6", "basis")])
def test_a_type_without_its_body_reads_by_the_catalogs_layout(gdb, name, variable):
    """clang's default debug info declares osg::Matrixf, sf::Transform and QMatrix3x3 (Qt 5
    and 6) without their bodies; their libraries fix their layouts, so they read at their addresses, and
    the summary says whose layout it took."""
    if libraries.missing(name):
        pytest.skip("%s headers not installed (apt-get install %s)"
                    % (name, " ".join(libraries.missing(name))))
    if not libraries.support.have("clang++"):
        pytest.skip("clang++ not installed")
    program = libraries.build(name, "clang++")
    many = [] if name == "2d" else [  # scan and diff take matrices
        "matrix scan &%s --count 1" % variable, "matrix diff %s %s" % (variable, variable)]
    lines, errors = run(gdb, program, STOP + [
        "python print(gdb.parse_and_eval('%s').type.strip_typedefs().sizeof)" % variable,
        "print " + variable, "matrix " + variable, "print $matrix_finite(%s)" % variable] + many)
    assert not NO_TRACEBACK.search(errors), errors
    assert "0" in lines  # the debug info has the type by name only
    expected = dict(libraries.expectations(name))[variable]
    assert history(lines)[1] == expected + CATALOG_LAYOUT
    assert history(lines)[2] == "1"
    assert any(line.startswith("  layout:      from the catalog (") for line in lines), lines
    scanned = [line for line in lines if line.startswith("matrix scan")]
    assert len(scanned) == len(many[:1]) and all(
        "1 elements of " in line and "layout from the catalog" in line for line in scanned)
    assert any(line.startswith("matrix diff") for line in lines) == bool(many), lines
    assert not any("element size" in line or "<matrix:" in line for line in lines), lines


@pytest.fixture(scope="module")
def declared_types():
    absent = libraries.missing_declared()
    if absent:
        pytest.skip("headers not installed (apt-get install %s)" % " ".join(absent))
    if not libraries.support.have("clang++"):
        pytest.skip("clang++ not installed")
    return libraries.build_declared("clang++")


def test_pointed_to_types_the_debug_info_declares_read_by_the_catalogs_layout(
        gdb, declared_types):
    """glm, Eigen and Qt values built by a library without debug info, held by pointers in a
    program whose debug info only declares their types: `*p` reads each by the catalog's
    layout; glm's quaternion and Eigen's AngleAxis, whose layouts the catalog does not fix,
    keep the marker; a pointer to unreadable memory says so."""
    expected = libraries.support.expectations(libraries.DECLARED_SOURCE)
    names = [name for name, _ in expected] + ["rotation", "eigen_axis_angle", "dangling"]
    shown, errors, _ = printed(gdb, declared_types, ["*" + name for name in names])
    assert list(zip(names, shown)) == expected + [
        ("rotation", CLANG_MARKER), ("eigen_axis_angle", CLANG_MARKER),
        ("dangling", "<matrix: cannot read 64 bytes at 0x10>")]
    assert not NO_TRACEBACK.search(errors)


def test_a_declared_value_with_no_address_says_so(gdb, declared_types):
    """A convenience variable holds a copy of a value of a type the debug info has by name
    only: GDB copied its 0 bytes and gives it no address, so there is nothing to read."""
    lines, errors = run(gdb, declared_types, STOP + ["set $copy = *pose", "print $copy",
                                                     "print $matrix_finite($copy)"])
    assert not NO_TRACEBACK.search(errors), errors
    assert history(lines) == {1: "<matrix: value not in memory, and the debug info has "
                                 "glm::mat<4, 4, float, glm::packed_highp> by name only>",
                              2: "0"}


def test_scan_diff_and_functions_take_the_catalogs_size(gdb, declared_types):
    """matrix scan over a pointer to a declared type steps by the catalog's size (64 bytes
    for glm::mat4), not 0; matrix diff and $matrix_* read the same bytes."""
    lines, errors = run(gdb, declared_types, STOP + [
        "matrix scan poses --count 3 --list all", "matrix diff *pose *moved",
        "print $matrix_translation(*moved, 0)", "print $matrix_count_nonfinite(poses, 3)",
        "print $matrix_rotation(*pose, 2)"])
    assert not NO_TRACEBACK.search(errors), errors
    assert any(line.startswith("matrix scan poses: 3 elements of const glm::mat4 (float32, "
                               "column-major, layout from the catalog)") for line in lines), lines
    # the library's three: the pose, the identity, the pose moved by (1, 0, 0)
    assert lines[lines.index("--list all (3):") + 1:][:3] == [
        "  [0] T=(1, 2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, 4)",
        "  [1] T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)",
        "  [2] T=(2, 2, 3) R[xyz]=(10°, 20°, 30°) S=(2, 3, 4)"]
    assert "  translation    min (0, 0, 0)  max (2, 2, 3)" in lines
    assert "  *moved**pose^-1 (parent frame): T=(1, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)" in lines
    assert [line for line in lines if line.startswith("  layout:")] == [
        "  layout:      %s: from the catalog (64 bytes): the debug info has the type's name only"
        % name for name in ("*pose", "*moved")]
    values = history(lines)
    assert float(values[1]) == 2.0 and values[2] == "0"
    assert float(values[3]) == pytest.approx(30.0, abs=1e-4)


def test_a_registration_matches_a_typedef_name(gdb):
    """ODE fixes no layout for dMatrix4 (a dReal[16]): registering the typedef's name gives
    it one, where the array's numbers fit both; a typedef the catalog reads keeps its reading
    (dMatrix3) unless the registration overrides it."""
    if libraries.missing("ode"):
        pytest.skip("ODE headers not installed (apt-get install libode-dev)")
    program = libraries.build("ode", "g++")
    expected = dict(libraries.expectations("ode"))
    shown, errors, lines = printed(gdb, program, ["turned", "placed", "basis"], prelude=[
        "matrix register ^dMatrix4$ --layout row-major --scalar double",
        "matrix register ^dMatrix3$ --shape 3x3 --scalar double"])
    # spin turns 30 degrees about z; ODE names the 4x4's elements row by row (dM4E_XO: row x,
    # the origin's column)
    assert shown == ["T=(0, 0, 0) R[xyz]=(0°, 0°, 30°) S=(1, 1, 1)", expected["placed"],
                     expected["basis"]]
    assert not NO_TRACEBACK.search(errors)


def test_a_vtk_transform_reads_through_its_matrix_once_updated(gdb):
    """vtkTransform has no entry: its Matrix is a cache that Update() refreshes, so before
    it, after RotateZ(30), it still holds the identity (what the README says to do)."""
    if libraries.missing("vtk"):
        pytest.skip("VTK headers not installed (apt-get install libvtk9-dev)")
    program = libraries.build("vtk", "g++")
    lines, errors = run(gdb, program, STOP + [
        "print *pending->Matrix", "call pending->Update()", "print *pending->Matrix"])
    assert history(lines) == {1: "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)",
                              2: "T=(0, 0, 0) R[xyz]=(0°, 0°, 30°) S=(1, 1, 1)"}
    assert not NO_TRACEBACK.search(errors)


def test_a_class_whose_vtable_is_in_its_library_names_gs_flag(gdb):
    """g++ writes VTK's classes (their vtables are in libvtkCommon*) only with
    -femit-class-debug-always: without it the marker says so, and with it (the other tests'
    build) they read."""
    if libraries.missing("vtk"):
        pytest.skip("VTK headers not installed (apt-get install libvtk9-dev)")
    source, extra, linked, _ = libraries.LIBRARIES["vtk"]
    program = libraries.support.build(source, "g++", ("-g", "-O0") + tuple(extra),
                                      libraries=linked)
    shown, errors, _ = printed(gdb, program, ["world", "turn"])
    assert shown == ["<matrix: incomplete type: no definition in its debug info (g++ writes a "
                     "class with a vtable only where its vtable is: build with "
                     "-femit-class-debug-always; else the program only declares it)>",
                     dict(libraries.expectations("vtk"))["turn"]]
    assert not NO_TRACEBACK.search(errors)


def test_matrix_scan_reads_typedefd_arrays_by_their_name(gdb):
    """A pointer to a dMatrix3 and an array of them: the element type keeps its typedef's
    name, which says how the dReal[12] reads.  g++ writes `dMatrix3 rotations[2]` as a
    dReal[2][12] (the typedef's name is not in its debug info): a cast names it."""
    if libraries.missing("ode"):
        pytest.skip("ODE headers not installed (apt-get install libode-dev)")
    program = libraries.build("ode", "g++")
    lines, errors = run(gdb, program, STOP + ["matrix scan through --count 1",
                                              "matrix scan (dMatrix3 *)rotations --count 2"])
    found = [line.split(", numpy")[0] for line in lines if line.startswith("matrix scan")]
    assert found == ["matrix scan through: 1 elements of dMatrix3 (float64, row-major)",
                     "matrix scan (dMatrix3 *)rotations: 2 elements of dMatrix3 (float64, "
                     "row-major)"]
    assert "  rotation[xyz]  min (0°, 0°, 30°)  max (10°, 20°, 30°)" in lines


# values whose shape or type lives in the value and is no transform's (tests/fixtures)
RUN_TIME_LOOK_ALIKES = {"eigen": ["vector3", "empty"],
                        "opencv": ["plain_wide", "plain_bytes", "plain_color", "plain_empty"]}


@pytest.mark.parametrize("name", sorted(RUN_TIME_LOOK_ALIKES))
def test_a_run_time_shape_that_is_no_transform_keeps_gdbs_output(gdb, name):
    if libraries.missing(name):
        pytest.skip("%s headers not installed" % name)
    program, variables = libraries.build(name, "g++"), RUN_TIME_LOOK_ALIKES[name]
    shown, errors, _ = printed(gdb, program, variables)
    raw, _, _ = printed(gdb, program, ["/r " + variable for variable in variables])
    assert shown == raw and all(text.startswith("{") for text in shown), shown
    assert not NO_TRACEBACK.search(errors)


@pytest.mark.parametrize("name, variable", [("raylib", "rotation"), ("apple", "layer_turn")])
def test_the_raylib_and_apple_switches_turn_their_entries_off(gdb, name, variable):
    """A pure rotation, which fits both layouts, reads without an assumption (the entry
    knows the layout); with the family off it prints as GDB prints it."""
    if libraries.missing(name):
        pytest.skip("glm headers not installed (apt-get install libglm-dev)")
    program = libraries.build(name, "g++")
    wanted = dict(libraries.expectations(name))[variable]
    shown, errors, _ = printed(gdb, program, [variable])
    off, _, _ = printed(gdb, program, [variable],
                        prelude=["disable pretty-printer global matrix;" + name])
    raw, _, _ = printed(gdb, program, ["/r " + variable])
    assert (shown, off) == ([wanted], raw) and "assumed" not in wanted
    assert not NO_TRACEBACK.search(errors)


def test_apples_types_built_by_clang(gdb):
    """clang's own ext_vector_type vectors (g++ builds GCC's vector_size ones)."""
    if libraries.missing("apple"):
        pytest.skip("glm headers not installed (apt-get install libglm-dev)")
    if not libraries.support.have("clang++"):
        pytest.skip("clang++ not installed")
    expected = libraries.expectations("apple")
    names = [variable for variable, _ in expected]
    shown, errors, _ = printed(gdb, libraries.build("apple", "clang++"), names)
    assert list(zip(names, shown)) == expected
    assert not NO_TRACEBACK.search(errors)
