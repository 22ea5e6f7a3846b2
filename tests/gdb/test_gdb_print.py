"""`print` and friends on every catalog type, in both GDBs, exact lines."""

import os
import shutil

from debugger_common import catalog

from gdb_harness import (LOAD, NO_TRACEBACK, ROOT, STOP, USER_TYPE, assert_prints_expectations,
                         history, printed, run, support)

EXPECTED = support.expectations("matrices.cpp")
WORLD = dict(EXPECTED)["world"]
MIRROR = dict(EXPECTED)["mirror"]
IDENTITY = "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)"
REGISTER = "matrix register " + USER_TYPE


def test_every_fixture_value_prints_its_summary(gdb, matrices):
    assert_prints_expectations(gdb, matrices, EXPECTED, before=[REGISTER])


def test_pointer_reference_array_and_vector(gdb, matrices):
    shown, _, _ = printed(gdb, matrices, ["*world_ptr", "world_ref", "several", "many",
                                          "world_ptr == &world"])
    assert shown == [WORLD, WORLD, "{%s, %s, %s}" % (WORLD, MIRROR, IDENTITY),
                     "std::vector of length 2, capacity 2 = {%s, %s}" % (WORLD, MIRROR), "true"]


def test_a_registration_after_a_print_shows_at_the_next_print(gdb, matrices):
    """The printers' name cache holds what the catalog said when it was filled: each later
    registration (of a name seen as no matrix, then of it again) shows at the next print,
    as in a GDB that had it from the start."""
    column_major = "matrix register ^MyTransform$ --offset 8 --scalar double --layout " \
        "column-major"
    lines, errors = run(gdb, matrices, STOP + ["print user", REGISTER, "print user",
                                               column_major, "print user"])
    shown = history(lines)
    fresh, _, _ = printed(gdb, matrices, ["user"], prelude=[column_major])
    assert shown[1].startswith("{id = 42, rows = ")
    assert shown[2] == dict(EXPECTED)["user"]
    assert shown[3] == fresh[0] and fresh[0] != shown[2]
    assert not NO_TRACEBACK.search(errors), errors


def test_info_locals_and_bt_full(gdb, matrices):
    lines, _ = run(gdb, matrices, STOP + ["info locals", "bt full"])
    assert "world = " + WORLD in lines
    assert "        world = " + WORLD in lines  # bt full indents the locals
    assert "eigen_affine = " + dict(EXPECTED)["eigen_affine"] in lines


def test_values_that_are_no_matrix_keep_gdbs_output(gdb, matrices):
    names = ["not_a_matrix", "plain", "world.value[3]", "many.size()"]
    with_printers, _, _ = printed(gdb, matrices, names)
    without, _, _ = printed(gdb, matrices, names, load=False)
    assert with_printers == without
    assert with_printers[0] == "{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16}"


def test_print_raw_gives_gdbs_own_output(gdb, matrices):
    raw, _, _ = printed(gdb, matrices, ["/r world", "/r eigen_world"])
    plain, _, _ = printed(gdb, matrices, ["world", "eigen_world"], load=False)
    assert raw == plain
    assert raw[0].startswith("{value = {{{x = 1.73205078")


def test_finish_shows_the_returned_matrix(gdb, matrices):
    lines, _ = run(gdb, matrices, ["break make_world", "run", "finish"])
    assert "Value returned is $1 = " + WORLD in lines


def test_core_file(gdb, matrices, tmp_path):
    core = str(tmp_path / "matrices.core")
    lines, _ = run(gdb, matrices, STOP + ["gcore " + core])
    assert os.path.exists(core), lines
    lines, errors = run(gdb, matrices, ["frame 1", "print world", "print eigen_compact",
                                        "print many"], core=core)
    values = history(lines)
    assert values[1] == WORLD
    assert values[2] == dict(EXPECTED)["eigen_compact"]
    assert values[3] == "std::vector of length 2, capacity 2 = {%s, %s}" % (WORLD, MIRROR)


def test_loading_twice_is_harmless_and_lists_the_families(gdb, matrices):
    lines, errors = run(gdb, matrices, ["source " + LOAD, "python import gdb_printers; "
                                        "gdb_printers.register()", "info pretty-printer"]
                        + STOP + ["print world"])
    families = sorted(catalog.FAMILIES)
    listing = lines[lines.index("  matrix"):lines.index("  matrix") + 1 + len(families)]
    assert listing == ["  matrix"] + ["    " + family for family in families]
    assert {"arrays", "directx", "eigen", "glm", "qt", "unreal", "user", "assimp", "bullet", "osg",
            "ogre", "irrlicht", "opencv", "sfml", "cglm", "cairo", "box2d"} <= set(families)
    assert lines.count("  matrix") == 1
    assert history(lines)[1] == WORLD
    assert not errors.strip() or not NO_TRACEBACK.search(errors)


def test_python_import_where_the_package_is_importable(gdb, matrices):
    lines, _ = run(gdb, matrices, STOP + ["print world"], load=False, before=[
        "python import sys; sys.path.append(%r)" % ROOT,
        "python import gdb_printers; gdb_printers.register()"])
    assert history(lines)[1] == WORLD


def test_load_py_from_another_pythons_site_packages(gdb, matrices, tmp_path):
    """As pip would install it into a virtualenv: load.py finds its own packages there."""
    site = tmp_path / "venv" / "lib" / "python3.12" / "site-packages"
    for package in ("gdb_printers", "matrix_decompose", "debugger_common"):
        shutil.copytree(os.path.join(ROOT, package), str(site / package),
                        ignore=shutil.ignore_patterns("__pycache__"))
    (site / "struct.py").write_text("raise ImportError('a foreign module shadowed GDB')\n")
    lines, errors = run(gdb, matrices, STOP + [
        "print world", "python import gdb_printers, struct; "
        "print(gdb_printers.__file__.startswith(%r), struct.__file__.startswith(%r))"
        % (str(site), str(site))], load=False, before=["source %s" % (site / "gdb_printers" /
                                                                       "load.py")])
    assert history(lines)[1] == WORLD
    assert "True False" in lines
    assert not NO_TRACEBACK.search(errors)


def test_disable_one_family(gdb, matrices):
    shown, _, lines = printed(gdb, matrices, ["world", "eigen_world", "array16"],
                              prelude=["disable pretty-printer global matrix;glm"])
    raw, _, _ = printed(gdb, matrices, ["world"], load=False)
    assert shown == [raw[0], WORLD, WORLD]
    assert "1 printer disabled" in lines


def test_disable_after_printing(gdb, matrices):
    """A matrix struct printed once is answered from the lookup's cache: disabling still holds."""
    # a vector's elements are of the struct type itself (glm::mat<4, 4, float, ...>)
    lines, _ = run(gdb, matrices, STOP + [
        "print many", "disable pretty-printer global matrix;glm", "print many",
        "enable pretty-printer global matrix;glm", "print many",
        "disable pretty-printer global matrix", "print many",
        "enable pretty-printer global matrix", "print many"])
    shown = "std::vector of length 2, capacity 2 = {%s, %s}" % (WORLD, MIRROR)
    raw, _, _ = printed(gdb, matrices, ["many"], load=False)
    assert WORLD not in raw[0]
    assert [history(lines)[index] for index in range(1, 6)] == [shown, raw[0], shown, raw[0],
                                                                 shown]


def test_settings(gdb, matrices):
    shown, errors, lines = printed(gdb, matrices, ["world", "dworld", "world", "not_a_matrix",
                                                   "array16", "array44", "projection"], prelude=[
        "set matrix order zyx", "show matrix order", "set matrix order bogus",
        "set matrix precision 3", "set matrix ascii on", "show matrix ascii",
        "set matrix precision 0", "show matrix precision",
        "print world", "print dworld", "set matrix ascii off", "set matrix order xyz",
        "set matrix arrays on", "print world", "print not_a_matrix",
        "set matrix arrays off", "print array16", "set matrix arrays row-major",
        "print array44", "set matrix depth d3d"])
    values = history(lines)
    assert values[1] == "T=(1, 2, 3) R[zyx]=(30deg, 0deg, 0deg) S=(2, 3, 4)"
    assert values[2] == "T=(-4, 5.5, 0) R[zyx]=(28.5deg, 22.2deg, -1.12deg) S=(1, 1, 1)"
    assert values[3] == "T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4)"
    assert values[4].startswith("projective: ")  # arrays on: every float[16] is a matrix
    assert values[5].startswith("{1.73205078, 1, 0, 0, -1.5")  # arrays off
    assert values[6] == WORLD  # array44 is stored row by row
    assert "matrix order is zyx." in lines
    assert "matrix ascii is on." in lines
    assert "matrix precision is 3." in lines
    assert "matrix order: unknown Euler convention 'bogus': use three of x, y, z, lowercase for " \
        "extrinsic, uppercase for intrinsic" in errors
    assert "matrix precision: precision must be 1 to 17, got 0" in errors
    assert not NO_TRACEBACK.search(errors)


def test_show_matrix_lists_every_setting(gdb, matrices):
    lines, _ = run(gdb, matrices, ["set matrix precision 4", "show matrix"])
    assert lines == ["matrix order is xyz.", "matrix angles is smallest.",
                     "matrix precision is 4.", "matrix ascii is off.",
                     "matrix arrays is auto.", "matrix depth is auto.", "matrix debug is off.",
                     "matrix children is auto."]
    # the same form as one setting's show
    assert run(gdb, matrices, ["show matrix precision"])[0] == ["matrix precision is 6."]


def test_help_matrix_documents_everything(gdb, matrices):
    lines, _ = run(gdb, matrices, ["help matrix"])
    text = "\n".join(lines)
    assert lines[0] == "Show 4x4 transforms as translation, rotation in degrees and scale."
    for needle in ("matrix EXPR [--order O] [--angles A] [--layout L] [--depth gl|d3d]",
                   "matrix register REGEX", "  order ", "  angles ", "  precision ", "  ascii ", "  arrays ",
                   "  depth ", "  children ", "$matrix_finite(M)", "$matrix_rotation(M, I)",
                   "print/r M", "matrix register -- Show a type of your own as a matrix."):
        assert needle in text


REPORT_WORLD = """\
matrix (4x4, float32, stored column-major)
  stored:
         1.73205             1             0             0
            -1.5       2.59808             0             0
               0             0             4             0
               1             2             3             1
  M (rows, acting on column vectors):
         1.73205          -1.5             0             1
               1       2.59808             0             2
               0             0             4             3
               0             0             0             1
  summary:     T=(1, 2, 3) R[zyx]=(30°, 0°, 0°) S=(2, 3, 4)
  translation: (1, 2, 3)
  rotation:    zyx (30°, 0°, 0°)
  or:          zyx (-150°, 180°, 180°) (the same rotation)
  scale:       (2, 3, 4)
  quaternion:  w=0.965926 x=0 y=0 z=0.258819
  axis-angle:  30° about (0, 0, 1)
  shear:       (0, 0, 0) (xy, xz, yz)
  determinant: 24
  residual:    4.49e-09
  flags:       none""".splitlines()


def test_matrix_command_report(gdb, matrices):
    lines, errors = run(gdb, matrices, STOP + [
        "matrix world --order zyx", "matrix world_ptr --order zyx", "matrix projection",
        "matrix not_a_matrix --layout row-major", "matrix plain", "matrix",
        "matrix world --order abc", "matrix nosuchvariable"])
    start = lines.index(REPORT_WORLD[0])
    assert lines[start:start + len(REPORT_WORLD)] == REPORT_WORLD
    assert lines[start + len(REPORT_WORLD):start + 2 * len(REPORT_WORLD)] == REPORT_WORLD
    assert "  summary:     " + dict(EXPECTED)["projection"] in lines
    assert "matrix (4x4, float32, stored row-major)" in lines
    assert "matrix: Plain is no matrix type (see `help matrix`, `matrix register`)" in errors
    assert "usage: matrix EXPR [--order O] [--angles A] [--layout L] [--depth gl|d3d]" in errors
    assert "unknown Euler convention 'abc': axes must be x, y, z" in errors
    assert 'No symbol "nosuchvariable" in current context.' in errors
    assert not NO_TRACEBACK.search(errors)


def test_register_at_the_prompt_from_python_and_from_a_file(gdb, matrices, tmp_path):
    user = dict(EXPECTED)["user"]
    raw, _, _ = printed(gdb, matrices, ["user"])
    assert raw[0].startswith("{id = 42, rows = ")
    at_prompt, errors, _ = printed(gdb, matrices, ["user"], prelude=[REGISTER])
    from_python, _, _ = printed(gdb, matrices, ["user"], prelude=[
        "python import gdb_printers; gdb_printers.register_type(%r)" % USER_TYPE])
    (tmp_path / ".matrix-types").write_text("# our types\nmatrix register %s\n"
                                            "register ^Broken$ --scalar int\n" % USER_TYPE)
    # the start directory's file is read once GDB's auto-load safe-path trusts the directory
    from_file, file_errors, _ = printed(gdb, matrices, ["user"], cwd=str(tmp_path), load=False,
                                        before=["add-auto-load-safe-path %s" % tmp_path,
                                                "source " + LOAD])
    assert at_prompt == from_python == from_file == [user]
    assert "matrix: %s:3: unknown scalar 'int' (expected float or double)" % (
        tmp_path / ".matrix-types") in file_errors
    _, bad, _ = printed(gdb, matrices, [], prelude=["matrix register", "matrix register x --bad 1"])
    assert "usage: matrix register REGEX [--layout L] [--scalar float|double] [--offset N]" in bad
    assert not NO_TRACEBACK.search(errors + file_errors + bad)


def test_convenience_functions(gdb, matrices):
    shown, errors, _ = printed(gdb, matrices, [
        "$matrix_finite(world)", "$matrix_finite(broken)", "$matrix_translation(world, 2)",
        "$matrix_rotation(world, 2)", "$matrix_scale(world_ptr, 0)", "$matrix_determinant(world)",
        "$matrix_rotation(dworld, 1) > 19.99 && $matrix_rotation(dworld, 1) < 20.01",
        "$matrix_translation(projection, 0)"])
    assert shown[:4] == ["1", "0", "3", "30.000000834826057"] or \
        shown[:3] == ["1", "0", "3"] and abs(float(shown[3]) - 30) < 1e-5
    assert abs(float(shown[4]) - 2) < 1e-6
    assert abs(float(shown[5]) - 24) < 1e-4
    assert shown[6:] == ["true", "nan(0x8000000000000)"]
    _, errors, _ = printed(gdb, matrices, ["$matrix_scale(plain, 0)", "$matrix_scale(world)",
                                           "$matrix_scale(world, 5)"])
    assert "$matrix_scale: Plain is no matrix type" in errors
    assert "$matrix_scale needs an index: $matrix_scale(M, 0|1|2)" in errors
    assert "$matrix_scale: index must be 0, 1 or 2, got 5" in errors
    assert not NO_TRACEBACK.search(errors)


def test_breakpoint_condition(gdb, bad_input):
    lines, errors = run(gdb, bad_input, ["break update if $matrix_finite(world) == 0", "run",
                                         "print step", "print world"])
    assert history(lines) == {1: "2", 2: "non-finite: inf at [12] (row 0, column 3)"}
    assert not NO_TRACEBACK.search(errors)


def test_children_on_the_command_line_when_asked(gdb, matrices):
    shown, _, _ = printed(gdb, matrices, ["world", "basis"], prelude=["set matrix children on"])
    assert shown[0] == WORLD + " = {translation = (1, 2, 3), rotation = (0°, 0°, 30°), " \
        "scale = (2, 3, 4), quaternion = (0.965926, 0, 0, 0.258819), row0 = (1.73205, -1.5, 0, " \
        "1), row1 = (1, 2.59808, 0, 2), row2 = (0, 0, 4, 3), row3 = (0, 0, 0, 1)}"
    assert shown[1] == dict(EXPECTED)["basis"] + " = {rotation = (45°, 0°, 0°), " \
        "scale = (2, 2, 2), quaternion = (0.92388, 0.382683, 0, 0), row0 = (2, 0, 0, 0), " \
        "row1 = (0, 1.41421, -1.41421, 0), row2 = (0, 1.41421, 1.41421, 0), row3 = (0, 0, 0, 1)}"
