"""Issue 12 in GDB: the C locale, $matrix_* argument errors, unknown settings, registration
sizes, and `.matrix-types` files that are hostile, broken or from an untrusted directory."""

import os

import pytest

from gdb_harness import LOAD, NO_TRACEBACK, STOP, history, printed, run, support

WORLD = "T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(1, 1, 1)"
WORLD_ASCII = WORLD.replace("°", "deg")
C_LOCALE = {"LC_ALL": "C", "LANG": "C"}


@pytest.fixture(scope="module")
def robustness():
    return support.build("robustness.cpp")


def test_the_c_locale_writes_deg_and_follows_the_charsets(gdb, robustness):
    lines, errors = run(gdb, robustness, STOP + [
        "print world", "matrix world", "set charset UTF-8", "print world",
        "set host-charset ASCII", "print world", "set charset ISO-8859-1", "print world",
        "set charset ASCII", "print world"], env=C_LOCALE)
    shown = history(lines)
    assert shown[1] == WORLD_ASCII  # GDB under LC_ALL=C: ASCII both ways
    assert "  rotation:    xyz (0deg, 0deg, 30deg)" in lines
    assert shown[2] == WORLD
    assert shown[3] == WORLD_ASCII  # the host charset cannot show it
    assert shown[4] == WORLD.replace("°", "\ufffd")  # Latin-1's byte 0xb0, read here as UTF-8
    assert shown[5] == WORLD_ASCII
    assert not NO_TRACEBACK.search(errors), errors


def test_a_utf8_locale_keeps_the_degree_sign(gdb, robustness):
    shown, errors, _ = printed(gdb, robustness, ["world"])
    assert shown == [WORLD] and not NO_TRACEBACK.search(errors)


def test_convenience_function_argument_errors_are_one_line(gdb, robustness):
    lines, errors = run(gdb, robustness, STOP + ["print " + expression for expression in (
        "$matrix_rotation(world, 1, 2)", "$matrix_finite(world, 1)",
        "$matrix_rotation(world, 1.5)", "$matrix_rotation(world, -1)", "$matrix_rotation(world, 3)",
        "$matrix_rotation(world, world)",
        "$matrix_scale(1, 0)", "$matrix_rotation(world, 2.0)", "$matrix_translation(plain, 1)",
        "$matrix_translation(grid, 2)", "$matrix_finite(plain)")])
    assert errors.strip().splitlines() == [
        "$matrix_rotation takes a matrix and an index: $matrix_rotation(M, 0|1|2)",
        "$matrix_finite takes one matrix: $matrix_finite(M)",
        "$matrix_rotation: index must be 0, 1 or 2, got 1.5",
        "$matrix_rotation: index must be 0, 1 or 2, got -1",
        "$matrix_rotation: index must be 0, 1 or 2, got 3",
        "$matrix_rotation: the index must be a number 0, 1 or 2, got " + WORLD,
        "$matrix_scale: int is no matrix type (see `help matrix`, `matrix register`)",
    ], errors
    # only the good calls print: an index of 2.0 is 2; plain arrays (GDB passes them as
    # pointers) are read as float[16] and double[4][4]
    shown = history(lines)
    assert abs(float(shown[1]) - 30) < 1e-4
    assert [shown[2], shown[3], shown[4]] == ["2", "6", "1"]


def test_show_matrix_rejects_an_unknown_name(gdb, robustness):
    lines, errors = run(gdb, robustness, ["show matrix bogus", "show matrix order"])
    assert errors.strip() == "unknown setting 'bogus' (one of order, angles, precision, ascii, " \
        "arrays, depth, debug, children)"
    assert lines == ["matrix order is xyz."]


def test_register_checks_the_offset_against_the_type(gdb, robustness):
    lines, errors = run(gdb, robustness, [
        "matrix register ^Short68$ --scalar double", "matrix register ^Short68$ --offset 8",
        "matrix register ^Short68$ --offset 4"] + STOP + ["print short68"])
    assert errors.strip().splitlines() == [
        "Short68: 68 bytes where 128 are needed", "Short68: 68 bytes where 72 are needed"]
    assert history(lines) == {1: "zero matrix"}  # read from offset 4: all zeros


def _trusting(directory):
    return dict(load=False, before=["add-auto-load-safe-path %s" % directory, "source " + LOAD])


def test_an_untrusted_start_directory_is_reported_not_read(gdb, robustness, tmp_path):
    (tmp_path / ".matrix-types").write_text("register ^HoldTransform$ --offset 8\n")
    untrusted, errors, _ = printed(gdb, robustness, ["hold"], cwd=str(tmp_path))
    directory = os.path.realpath(str(tmp_path))
    assert errors.splitlines()[0] == (
        "matrix: %s/.matrix-types: not loaded: %s is not in `auto-load safe-path`; trust it with "
        "`add-auto-load-safe-path %s` before the printers load, or read the file with "
        "`matrix load FILE`" % (tmp_path, directory, directory))
    assert untrusted[0].startswith("{padding = 0, values = ")
    trusted, errors, _ = printed(gdb, robustness, ["hold"], cwd=str(tmp_path),
                                 **_trusting(directory))
    assert trusted == ["T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)"] and errors == ""
    loaded, errors, lines = printed(gdb, robustness, ["hold"], cwd=str(tmp_path), prelude=[
        "matrix load %s" % (tmp_path / ".matrix-types")])
    assert loaded == trusted
    assert "matrix: 1 registration read from %s" % (tmp_path / ".matrix-types") in lines


def test_hostile_files_are_refused_in_one_line(gdb, robustness, tmp_path):
    for name, target in (("zero", "/dev/zero"), ("stdin", "/dev/stdin"),
                         ("dangling", str(tmp_path / "missing"))):
        os.symlink(target, str(tmp_path / name))
    os.mkfifo(str(tmp_path / "fifo"))
    (tmp_path / "huge").write_bytes(b"# padding\n" * 200000)
    lines, errors = run(gdb, robustness, ["matrix load %s" % (tmp_path / name) for name in
                                          ("zero", "stdin", "dangling", "fifo", "huge", "none")],
                        timeout=60)
    assert errors.strip().splitlines() == [
        "matrix: %s/zero: not a regular file, not read" % tmp_path,
        "matrix: %s/stdin: not a regular file, not read" % tmp_path,
        "matrix: %s/dangling: a dangling symlink, not read" % tmp_path,
        "matrix: %s/fifo: not a regular file, not read" % tmp_path,
        "matrix: %s/huge: larger than 1048576 bytes, not read" % tmp_path,
        "matrix: %s/none: no such file" % tmp_path]
    assert not NO_TRACEBACK.search(errors)


def test_bad_lines_are_reported_and_the_others_kept(gdb, robustness, tmp_path):
    types = tmp_path / "types"
    types.write_bytes(b"register ^(\\w+)+$\nregister [[:alpha:]\n\xff\xfe register ^Short68$\n"
                      b"register Transform\nregister ^Hold\\w+$ --offset 8\n")
    shown, errors, _ = printed(gdb, robustness, ["hold", "long_name", "world"],
                               env={"MATRIX_TYPES_FILE": str(types)}, timeout=60)
    assert errors.strip().splitlines() == [
        "matrix: %s:1: regex ^(\\w+)+$ has a repeat inside a repeat (as in (\\w+)+), which can "
        "take exponential time; write it without nesting" % types,
        "matrix: %s:2: bad regex [[:alpha:]: Possible nested set at position 1" % types,
        "matrix: %s:3: not UTF-8 (byte 0xff at column 1), line skipped" % types]
    # the backslash is kept: ^Hold\w+$ matches HoldTransform
    assert shown[0] == "T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)"
    assert shown[1].startswith("{values = ")
    assert shown[2] == WORLD


def test_a_bare_word_never_shadows_a_catalog_type(gdb, tmp_path):
    matrices = support.build("matrices.cpp")
    expected = dict(support.expectations("matrices.cpp"))
    types = tmp_path / "types"
    types.write_text("register Transform\nregister ^Eigen::Matrix<.*>$ --offset 4\n")
    shown, errors, _ = printed(gdb, matrices, ["eigen_affine", "eigen_world"],
                               env={"MATRIX_TYPES_FILE": str(types)})
    assert shown == [expected["eigen_affine"], expected["eigen_world"]]
    # the line the catalog overrules is kept, and said so (issue 22)
    assert errors == ("matrix: %s:2: ^Eigen::Matrix<.*>$ matches catalog types (eigen), which "
                      "keep their reading; add --override-catalog to read them as registered\n"
                      % types)
    types.write_text("register ^Eigen::Matrix<.*>$ --offset 4 --override-catalog\n")
    shown, _, _ = printed(gdb, matrices, ["eigen_world"], env={"MATRIX_TYPES_FILE": str(types)})
    assert shown != [expected["eigen_world"]]  # said explicitly: the registration reads it


def test_a_trusted_directory_whose_file_is_a_device_starts_at_once(gdb, robustness, tmp_path):
    os.symlink("/dev/stdin", str(tmp_path / ".matrix-types"))
    shown, errors, _ = printed(gdb, robustness, ["world"], cwd=str(tmp_path), timeout=60,
                               **_trusting(os.path.realpath(str(tmp_path))))
    assert shown == [WORLD]
    assert errors.strip() == "matrix: %s/.matrix-types: not a regular file, not read" % tmp_path
