"""Issue 12 in LLDB: the C locale, registration sizes and markers, Python warnings, and
`.matrix-types` files that are hostile, broken or from an untrusted directory."""

import os

import pytest

import lldb_harness
from lldb_harness import IMPORT, NO_TRACEBACK

WORLD = "T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(1, 1, 1)"
HOLD = "T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)"
TRUST_START_DIRECTORY = ["settings set target.load-cwd-lldbinit true", IMPORT]


@pytest.fixture(scope="module")
def robustness():
    return lldb_harness.support.build("robustness.cpp", "clang++", ("-g", "-O0"))


def _clean(run):
    assert not NO_TRACEBACK.search(run.stdout + run.stderr), run.stdout + run.stderr
    assert "Warning" not in run.stdout + run.stderr, run.stdout + run.stderr


def test_the_c_locale_writes_deg(robustness):
    run = lldb_harness.run(robustness, ["frame variable world", "matrix world"],
                           env={"LC_ALL": "C", "LANG": "C"})
    _clean(run)
    assert run.first("frame variable world") == "(glm::mat4) world = " + WORLD.replace("°", "deg")
    assert "  rotation:    xyz (0deg, 0deg, 30deg)" in run.output("matrix world")
    utf8 = lldb_harness.run(robustness, ["frame variable world"])
    assert utf8.first("frame variable world") == "(glm::mat4) world = " + WORLD


def test_register_checks_the_offset_and_the_marker_says_what_is_missing(robustness):
    run = lldb_harness.run(robustness, [
        "matrix register ^Short6[8]$ --offset 8", "frame variable short68",
        "matrix register ^Short68$ --scalar double"])
    assert run.first("frame variable short68") == \
        "(Short68) short68 = <matrix: 68 bytes where 72 are needed>"
    assert run.stderr.strip() == "error: Short68: 68 bytes where 128 are needed"


def test_a_regex_python_warns_about_is_refused_without_the_warning(robustness):
    run = lldb_harness.run(robustness, ["matrix register [[:alpha:]"])
    assert run.stderr.strip() == "error: bad regex [[:alpha:]: Possible nested set at position 1"
    _clean(run)


def test_an_untrusted_start_directory_is_reported_not_read(robustness, tmp_path):
    types = tmp_path / ".matrix-types"
    types.write_text("register ^HoldTransform$ --offset 8\n")
    untrusted = lldb_harness.run(robustness, ["frame variable hold"], cwd=str(tmp_path))
    assert untrusted.output(IMPORT) == [
        "matrix: %s: not loaded: LLDB reads files from the start directory only with "
        "`settings set target.load-cwd-lldbinit true` (set before the formatters load); or "
        "read the file with `matrix load FILE`" % types]
    assert untrusted.first("frame variable hold") == "(HoldTransform) hold = {"
    trusted = lldb_harness.run(robustness, ["frame variable hold"], cwd=str(tmp_path),
                               load=False, before=TRUST_START_DIRECTORY)
    assert trusted.output(IMPORT) == []
    assert trusted.first("frame variable hold") == "(HoldTransform) hold = " + HOLD
    loaded = lldb_harness.run(robustness, ["matrix load %s" % types, "frame variable hold"],
                              cwd=str(tmp_path))
    assert loaded.output("matrix load %s" % types) == ["matrix: 1 registration read from %s"
                                                       % types]
    assert loaded.first("frame variable hold") == "(HoldTransform) hold = " + HOLD


def test_hostile_files_are_refused_in_one_line(robustness, tmp_path):
    for name, target in (("zero", "/dev/zero"), ("stdin", "/dev/stdin")):
        os.symlink(target, str(tmp_path / name))
    os.mkfifo(str(tmp_path / "fifo"))
    commands = ["matrix load %s" % (tmp_path / name) for name in ("zero", "stdin", "fifo")]
    run = lldb_harness.run(robustness, commands, timeout=60)
    _clean(run)
    for command, name in zip(commands, ("zero", "stdin", "fifo")):
        assert run.output(command) == ["matrix: %s/%s: not a regular file, not read" % (
            tmp_path, name), "matrix: 0 registrations read from %s/%s" % (tmp_path, name)]


def test_a_non_utf8_line_keeps_the_formatters_and_the_other_lines(robustness, tmp_path):
    types = tmp_path / "types"
    types.write_bytes(b"register ^(\\w+)+$\n\xff register ^Short68$\nregister Transform\n"
                      b"register ^Hold\\w+$ --offset 8\n")
    run = lldb_harness.run(robustness, ["frame variable hold long_name world", "matrix show order"],
                           env={"MATRIX_TYPES_FILE": str(types)}, timeout=60)
    _clean(run)
    assert run.output(IMPORT) == [
        "matrix: %s:1: regex ^(\\w+)+$ has a repeat inside a repeat (as in (\\w+)+), which can "
        "take exponential time; write it without nesting" % types,
        "matrix: %s:2: not UTF-8 (byte 0xff at column 1), line skipped" % types]
    shown = run.output("frame variable hold long_name world")
    assert shown[0] == "(HoldTransform) hold = " + HOLD  # the backslash is kept
    assert shown[-1] == "(glm::mat4) world = " + WORLD
    assert run.output("matrix show order") == ["order = xyz"]


def test_a_bare_word_never_shadows_a_catalog_type(tmp_path):
    matrices = lldb_harness.support.build("matrices.cpp", "clang++", ("-g", "-O0"))
    expected = dict(lldb_harness.support.expectations("matrices.cpp"))
    types = tmp_path / "types"
    types.write_text("register Transform\nregister ^Eigen::Matrix<.*>$ --offset 4\n")
    run = lldb_harness.run(matrices, ["frame variable eigen_affine eigen_world"],
                           env={"MATRIX_TYPES_FILE": str(types)})
    _clean(run)
    shown = [lldb_harness.value_line(line) for line in
             run.output("frame variable eigen_affine eigen_world")]
    assert shown == ["eigen_affine = " + expected["eigen_affine"],
                     "eigen_world = " + expected["eigen_world"]]


def test_registrations_share_one_formatter(robustness, tmp_path):
    # a regex formatter per registration made loading 30 000 lines take minutes in LLDB
    types = tmp_path / "types"
    types.write_text("".join("register ^Type%d$\n" % index for index in range(2000)))
    count = "script print(lldb.debugger.GetCategory('matrix').GetNumSummaries())"
    run = lldb_harness.run(robustness, [count], stop=None, up=False)
    many = lldb_harness.run(robustness, [count], stop=None, up=False,
                            env={"MATRIX_TYPES_FILE": str(types)})
    assert int(many.first(count)) == int(run.first(count)) + 1
