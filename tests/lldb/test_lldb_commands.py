"""The `matrix` command: report, settings, user registrations, help."""

import os

import lldb_harness
from lldb_harness import USER_TYPE

# LLDB's precedent for files in the start directory (its .lldbinit): trusted when this is true
TRUST_START_DIRECTORY = ["settings set target.load-cwd-lldbinit true", lldb_harness.IMPORT]

WORLD = "T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4)"
USER = "T=(-4, 5.5, 0) R[xyz]=(10°, 20°, 30°) S=(1, 1, 1)"
SETTINGS_SHOWN = ["order = xyz", "angles = smallest", "precision = 6", "ascii = off",
                  "arrays = auto", "depth = auto", "debug = off", "children = auto"]


def test_matrix_prints_the_full_report(matrices):
    run = lldb_harness.run(matrices, ["matrix world", "matrix world_ptr", "matrix several[1]",
                                      "matrix world --order zyx", "matrix array44"])
    run.assert_clean()
    report = run.output("matrix world")
    assert report[0] == "matrix (4x4, float32, stored column-major)"
    for line in ("  summary:     " + WORLD, "  translation: (1, 2, 3)",
                 "  rotation:    xyz (0°, 0°, 30°)", "  scale:       (2, 3, 4)",
                 "  quaternion:  w=0.965926 x=0 y=0 z=0.258819",
                 "  axis-angle:  30° about (0, 0, 1)", "  determinant: 24", "  flags:       none"):
        assert line in report
    assert run.output("matrix world_ptr") == report
    assert "  summary:     T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, -1) mirrored" in \
        run.output("matrix several[1]")
    assert "  rotation:    zyx (30°, 0°, 0°)" in run.output("matrix world --order zyx")
    assert "  summary:     " + WORLD in run.output("matrix array44")


def test_matrix_depth_option_changes_the_perspective_reading(matrices):
    run = lldb_harness.run(matrices, ["matrix projection", "matrix projection --depth d3d"])
    run.assert_clean()
    gl, d3d = run.output("matrix projection"), run.output("matrix projection --depth d3d")
    assert any("OpenGL depth [-1, 1] assumed" in line for line in gl)
    assert gl != d3d and any("[0, 1]" in line for line in d3d)


def test_matrix_on_a_value_that_is_no_matrix_is_an_error(matrices):
    run = lldb_harness.run(matrices, ["matrix plain"])
    assert run.output("matrix plain") == []
    assert run.stderr == ("error: plain is of type Plain, which is not a matrix type "
                          "(see matrix register)\n")


def test_matrix_with_a_bad_option_is_an_error(matrices):
    run = lldb_harness.run(matrices, ["matrix world --order xyy"])
    assert run.stderr.startswith("error: unknown Euler convention 'xyy'")
    assert "\n" not in run.stderr.rstrip("\n")


def test_matrix_of_an_unknown_name_is_one_error_line(matrices):
    run = lldb_harness.run(matrices, ["matrix nosuch"])
    assert run.stderr == "error: cannot evaluate nosuch: use of undeclared identifier 'nosuch'\n"


def test_settings_change_every_summary(matrices):
    run = lldb_harness.run(matrices, [
        "matrix show", "matrix set order ZYX", "v world", "matrix set precision 3", "v dworld",
        "matrix set ascii on", "v world", "matrix set arrays off", "v array16",
        "matrix set arrays on", "v not_a_matrix", "matrix show order", "matrix show"])
    run.assert_clean()
    assert run.output("matrix show", 0) == SETTINGS_SHOWN
    assert run.output("matrix set order ZYX") == ["order = ZYX"]
    assert run.output("v world", 0) == ["(glm::mat4) world = T=(1, 2, 3) R[ZYX]=(30°, 0°, 0°) "
                                        "S=(2, 3, 4)"]
    # extrinsic xyz (10°, 20°, 30°) is intrinsic ZYX (30°, 20°, 10°)
    assert run.output("v dworld") == ["(glm::dmat4) dworld = T=(-4, 5.5, 0) "
                                      "R[ZYX]=(30°, 20°, 10°) S=(1, 1, 1)"]
    assert run.output("v world", 1) == ["(glm::mat4) world = T=(1, 2, 3) "
                                        "R[ZYX]=(30deg, 0deg, 0deg) S=(2, 3, 4)"]
    assert run.first("v array16") == "(float[16]) array16 = {"
    assert run.output("v not_a_matrix")[0].startswith("(float[16]) not_a_matrix = projective:")
    assert run.output("matrix show order") == ["order = ZYX"]
    assert run.output("matrix show", 1) == ["order = ZYX", "angles = smallest", "precision = 3",
                                            "ascii = on",
                                            "arrays = on", "depth = auto", "debug = off",
                                            "children = auto"]


def test_a_bad_setting_is_refused(matrices):
    run = lldb_harness.run(matrices, ["matrix set precision 99"])
    assert run.stderr == "error: precision must be 1 to 17, got 99\n"


def test_matrix_register_shows_a_user_type(matrices):
    run = lldb_harness.run(matrices, ["frame variable user", "matrix register " + USER_TYPE,
                                      "frame variable user", "matrix user"])
    run.assert_clean()
    # before: only its double[4][4] member reads as a matrix
    before = run.output("frame variable user", 0)
    assert before[:3] == ["(MyTransform) user = {", "  id = 42", "  rows = %s {" % USER]
    assert run.output("matrix register " + USER_TYPE) == [
        "registered ^MyTransform$: 16 double values, row-major, at offset 8"]
    assert run.output("frame variable user", 1) == ["(MyTransform) user = " + USER]
    assert "  summary:     " + USER in run.output("matrix user")


COLUMN_MAJOR_USER = "matrix register ^MyTransform$ --offset 8 --scalar double --layout column-major"


def test_registering_the_same_type_again_changes_the_next_summary(matrices):
    """The formatters' type cache holds what the catalog said when it was filled: each later
    registration shows at the next print, as in an LLDB that had it from the start."""
    run = lldb_harness.run(matrices, ["frame variable user", "matrix register " + USER_TYPE,
                                      "frame variable user", COLUMN_MAJOR_USER,
                                      "frame variable user"])
    run.assert_clean()
    fresh = lldb_harness.run(matrices, ["frame variable user"], before=[COLUMN_MAJOR_USER])
    assert run.output("frame variable user", 1) == ["(MyTransform) user = " + USER]
    column_major = fresh.output("frame variable user")
    assert column_major[0].startswith("(MyTransform) user = ") and column_major[0] != \
        "(MyTransform) user = " + USER
    assert run.output("frame variable user", 2) == column_major


def test_a_bad_registration_is_refused(matrices):
    run = lldb_harness.run(matrices, ["matrix register ^MyTransform$ --scalar half"])
    assert run.stderr.startswith("error: unknown scalar 'half'")


def test_the_registrations_file_is_read_on_load(matrices, tmp_path):
    (tmp_path / ".matrix-types").write_text("# the team's types\nmatrix register %s\n" % USER_TYPE)
    in_directory = lldb_harness.run(matrices, ["frame variable user"], cwd=str(tmp_path),
                                    load=False, before=TRUST_START_DIRECTORY)
    in_directory.assert_clean()
    assert in_directory.output("frame variable user") == ["(MyTransform) user = " + USER]
    named = tmp_path / "types.txt"
    named.write_text("register %s\n" % USER_TYPE)
    by_variable = lldb_harness.run(matrices, ["frame variable user"],
                                   env={"MATRIX_TYPES_FILE": str(named)})
    by_variable.assert_clean()
    assert by_variable.output("frame variable user") == ["(MyTransform) user = " + USER]


def test_a_bad_line_in_the_registrations_file_is_reported_not_raised(matrices, tmp_path):
    types = tmp_path / ".matrix-types"
    types.write_text("register ^Broken$ --scalar half\nregister %s\n" % USER_TYPE)
    run = lldb_harness.run(matrices, ["frame variable user"], cwd=str(tmp_path), load=False,
                           before=TRUST_START_DIRECTORY)
    assert run.stderr == ""
    assert run.output(lldb_harness.IMPORT) == [
        "matrix: %s:1: unknown scalar 'half' (expected float or double)" % os.path.join(
            str(tmp_path), ".matrix-types")]
    assert run.output("frame variable user") == ["(MyTransform) user = " + USER]


def test_help_matrix_documents_the_commands_and_settings(matrices):
    run = lldb_harness.run(matrices, ["help matrix"], stop=None, up=False)
    run.assert_clean()
    text = "\n".join(run.output("help matrix"))
    for needle in ("matrix EXPR [--order O] [--angles A] [--layout L] [--depth gl|d3d]",
                   "matrix register REGEX",
                   "matrix set NAME VALUE", "matrix show [NAME]", "order", "precision", "ascii",
                   "arrays", "depth"):
        assert needle in text, needle


def test_children_follow_the_memory_and_the_settings(matrices):
    run = lldb_harness.run(matrices, [
        "matrix set children on", "frame variable world.translation", "expr world[3][0] = 10",
        "frame variable world.translation", "frame variable world", "matrix set order ZYX",
        "frame variable world.rotation"])
    run.assert_clean()
    assert run.output("frame variable world.translation", 0) == [
        "(float[3]) translation = (1, 2, 3) ([0] = 1, [1] = 2, [2] = 3)"]
    assert run.output("frame variable world.translation", 1) == [
        "(float[3]) translation = (10, 2, 3) ([0] = 10, [1] = 2, [2] = 3)"]
    assert run.output("frame variable world") == [
        "(glm::mat4) world = T=(10, 2, 3) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4)"]
    assert run.output("frame variable world.rotation") == [
        "(float[3]) rotation = (30°, 0°, 0°) ([0] = 30, [1] = 0, [2] = 0)"]


# issue 22: where the README and the behaviour disagreed

MISSING_MEMBER = "matrix register ^Plain$ --kind quaternion --x nope --y b --z b --w b"
FAMILIES_USAGE = "usage: matrix disable|enable FAMILY (FAMILY: glm, eigen,"


def test_a_registered_member_that_does_not_exist_is_named(matrices):
    # registered before the program is loaded: said when a value is shown
    early = lldb_harness.run(None, ["target create " + matrices, "breakpoint set -n stop_here",
                                    "run", "up", "frame variable plain", "matrix plain"],
                             before=[MISSING_MEMBER], stop=None, up=False)
    early.assert_clean()
    assert early.output(MISSING_MEMBER) == [
        "registered ^Plain$: 4 float values, column-major, at offset 0"]
    assert early.output("frame variable plain") == [
        "(Plain) plain = <matrix: Plain has no member nope>"]
    assert early.output("matrix plain") == ["<matrix: Plain has no member nope>"]
    # registered where LLDB knows the type: refused at once, and gone
    late = lldb_harness.run(matrices, [MISSING_MEMBER])
    assert late.stderr == "error: Plain has no member nope\n"


def test_a_registration_a_catalog_type_ignores_says_so(matrices):
    run = lldb_harness.run(matrices, ["matrix register ^glm::mat4$", "frame variable world",
                                      "matrix register ^D3DXMATRIX$ --layout row-major",
                                      "matrix register ^glm::mat4$ --override-catalog"])
    run.assert_clean()
    note = run.output("matrix register ^glm::mat4$")[1]
    # LLDB 16 spells glm's default qualifier (glm::packed_highp), later LLDBs omit it
    assert note.startswith("matrix: glm::mat4 (glm::mat<4, 4, float") and note.endswith(
        ") is a catalog type (glm), which keeps its reading; add --override-catalog to read "
        "it as registered"), note
    assert run.output("frame variable world") == ["(glm::mat4) world = " + WORLD]
    assert run.output("matrix register ^D3DXMATRIX$ --layout row-major")[1].startswith(
        "matrix: D3DXMATRIX is a catalog type (directx), which keeps its reading")
    assert len(run.output("matrix register ^glm::mat4$ --override-catalog")) == 1


def test_an_unknown_option_of_matrix_is_an_error_naming_it(matrices):
    run = lldb_harness.run(matrices, ["matrix world --bogus"])
    assert run.stderr == ("error: unknown option --bogus; usage: matrix EXPR [--order O] "
                          "[--angles A] [--layout L] [--depth gl|d3d] [--json]\n")


def test_matrix_disable_and_enable_one_family(matrices):
    run = lldb_harness.run(matrices, [
        "matrix disable glm", "frame variable world", "frame variable eigen_world",
        "matrix world", "matrix enable glm", "frame variable world", "help matrix",
        "matrix disable nosuch"])
    assert run.output("matrix disable glm") == [
        "matrix: glm disabled: its types show as the debugger shows them "
        "(`matrix enable glm` turns it back on)"]
    raw = run.output("frame variable world")
    assert raw[0] == "(glm::mat4) world = {" and raw[1] == "  value = {", raw
    assert run.output("frame variable eigen_world")[0].endswith(" = " + WORLD)  # eigen stays
    assert "  summary:     " + WORLD in run.output("matrix world")  # the command reads it
    assert run.output("matrix enable glm") == ["matrix: glm enabled: its types show as transforms"]
    assert run.output("frame variable world", 1) == ["(glm::mat4) world = " + WORLD]
    assert "matrix disable FAMILY / matrix enable FAMILY" in run.output("help matrix")
    assert run.stderr.startswith("error: unknown family 'nosuch'; " + FAMILIES_USAGE)
