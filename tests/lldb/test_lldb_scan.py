"""LLDB: `matrix scan` on every container form, with numpy and with numpy hidden, garbage
containers and `matrix diff`, on tests/fixtures/scan.cpp (clang++ with libstdc++ and libc++)."""

import re

import pytest

from lldb_harness import run
from scan_fixture import (CONTAINER_SCANS, HIDDEN, WITH_NUMPY, Report, check_container_scans,
                          check_interrupted, check_scan_expectations, interrupt_after_progress,
                          planted, scan_expectations)


def _report(result, command):
    return Report(result.output(command))


@pytest.mark.parametrize("env", [WITH_NUMPY, HIDDEN], ids=["numpy", "no-numpy"])
def test_planted_anomalies_at_their_indices(scan_program, env):
    result = run(scan_program, ["matrix scan big", "matrix scan big --limit 1"], env=env)
    result.assert_clean()
    report = _report(result, "matrix scan big")
    for name, indices in planted(1000).items():
        assert report.indices(name) == indices, name
    assert report.counts["affine"] == 997 and report.counts["mirrored"] == 2
    assert report.examples["non-finite"] == [(17, "non-finite: nan at [5] (row 1, column 1)")]
    if env is WITH_NUMPY:  # lldb-16 embeds /usr/bin/python3, which has python3-numpy
        assert re.search(r", numpy \d+\.\d+", report.header), report.header
    else:
        assert report.lines[1].startswith("numpy is not importable in this debugger's Python")
    limited = _report(result, "matrix scan big --limit 1")
    assert limited.indices("mirrored") == [400]
    assert "  ... 1 more: matrix scan big --list mirrored" in limited.lines


@pytest.mark.parametrize("env", [WITH_NUMPY, HIDDEN], ids=["numpy", "no-numpy"])
def test_a_million_elements(scan_libstdcxx, env):
    size = 1000000
    result = run(scan_libstdcxx, ["matrix scan big"], env=env,
                 before=["settings set target.run-args %d" % size], timeout=900)
    assert "Traceback" not in result.stdout + result.stderr
    report = _report(result, "matrix scan big")
    for name, indices in planted(size).items():
        assert report.indices(name) == indices, name
    assert report.counts["affine"] == size - 3


def test_every_container_form(scan_program):
    commands = list(CONTAINER_SCANS) + ["matrix scan array --list all"]
    result = run(scan_program, commands)
    result.assert_clean()
    found = [_report(result, command) for command in commands]
    check_container_scans(found[:-1])
    assert found[-1].indices("--list all") == list(range(64))


@pytest.mark.parametrize("env", [WITH_NUMPY, HIDDEN], ids=["numpy", "no-numpy"])
def test_garbage_containers_give_one_line(scan_program, env):
    commands = ["expr first_unreadable", "matrix scan dangling", "matrix scan backwards",
                "matrix scan huge", "matrix scan null_data"]
    result = run(scan_program, commands, env=env)
    result.assert_clean()
    first = int(result.first("expr first_unreadable").split(" = ")[1])
    dangling = _report(result, "matrix scan dangling")
    assert dangling.counts["unreadable"] == 20000 - first
    assert dangling.examples["unreadable"][0][0] == first
    assert [result.output(command) for command in commands[2:]] == [
        ["<matrix: begin is after end (-10 elements)>"],
        ["<matrix: size 1000000000000 is not plausible (64000000000000 bytes)>"],
        ["<matrix: null data pointer with 5 elements>"]]


def test_held_out_scene(scan_program):
    result = run(scan_program, ["expr held_out", "matrix scan scene"])
    indices = [int(n) for n in re.findall(r"\] = (-?\d+)", "\n".join(result.output(
        "expr held_out")))]
    assert len(indices) == 6
    report = _report(result, "matrix scan scene")
    kinds = ("non-finite", "degenerate", "mirrored", "sheared", "perspective",
             "non-uniform-scale")
    for kind, index in zip(kinds, indices):
        assert index in report.indices(kind), (kind, index, report.lines)
    assert report.counts["affine"] == 6000 - 3


@pytest.mark.parametrize("command, error", [
    ("matrix scan before", "matrix scan: glm::mat4 is no array, std::array, std::vector or "
                           "pointer"),
    ("matrix scan nodes", "matrix scan: element type Node is no matrix type"),
    ("matrix scan pointer", "is a pointer: give the element count with --count N"),
    ("matrix scan nodes --field nope", "matrix scan: Node has no member nope"),
    ("matrix scan big --list wobbly", "--list takes one of"),
    ("matrix diff before", "usage: matrix diff EXPR_A EXPR_B"),
])
def test_bad_arguments_are_one_line_errors(scan_libstdcxx, command, error):
    result = run(scan_libstdcxx, [command])
    assert error in result.stderr, result.stderr
    assert "Traceback" not in result.stdout + result.stderr


def test_diff_of_expressions_and_result_variables(scan_libstdcxx):
    result = run(scan_libstdcxx, ["matrix diff before after", "expr before", "expr after",
                                     "matrix diff $0 $1", "matrix diff before bases[0]"])
    result.assert_clean()
    assert "  after*before^-1 (parent frame): T=(5, 0, 0) R[xyz]=(0°, 0°, 20°) S=(1, 1, 1)" in \
        result.output("matrix diff before after")
    lines = result.output("matrix diff $0 $1")
    assert "  $1*$0^-1 (parent frame):   T=(5, 0, 0) R[xyz]=(0°, 0°, 20°) S=(1, 1, 1)" in lines
    assert "                             20° about (0, 0, 1)" in lines
    assert result.output("matrix diff before bases[0]") == [
        "<matrix: before is 4x4 and bases[0] is 3x3: no diff between different shapes>"]


def test_status_reports_numpy_in_lldbs_python(monkeypatch):
    import subprocess
    import matrix_install as install
    from scan_fixture import SYSTEM
    monkeypatch.setenv("PATH", SYSTEM["PATH"])
    _, python, _, _ = install.probe_lldb("lldb-16")
    version = subprocess.run(["/usr/bin/python3", "-c", "import numpy; print(numpy.__version__)"],
                             capture_output=True, text=True).stdout.strip()
    assert version and python.endswith("; numpy " + version), python
    monkeypatch.setenv("PYTHONPATH", HIDDEN["PYTHONPATH"])
    assert install.probe_lldb("lldb-16")[1].endswith(
        "; no numpy (numpy hidden by tests/shims/no-numpy)")


def test_ctrl_c_keeps_what_was_scanned(scan_libstdcxx):
    """SIGINT to LLDB during a long (pure-Python) scan: the report of what was scanned (LLDB
    itself drops an interrupted command's result, so the scan writes it out)."""
    import lldb_harness
    arguments = [lldb_harness.LLDB, "--no-lldbinit", "-b", "-o", lldb_harness.IMPORT,
                 "-o", "settings set target.run-args 1000000", "-o", "breakpoint set -n stop_here",
                 "-o", "run", "-o", "up", "-o", "matrix scan big", "-o",
                 "script print('still here')", scan_libstdcxx]
    out, errors = interrupt_after_progress(arguments, lldb_harness.environment(HIDDEN))
    lldb_run = lldb_harness.Run(out, errors)
    check_interrupted(Report(lldb_run.output("matrix scan big")), out, 1000000)
    assert lldb_run.output("script print('still here')") == ["still here"]
    assert "Traceback" not in out + errors


def test_fields_in_anonymous_members_and_the_messages(scan_fields, tmp_path):
    """tests/fixtures/scan_fields.cpp's `// scan:` lines: --field finds members of anonymous
    structs and unions, and the errors read as GDB's do."""
    import lldb_harness
    expected = scan_expectations("scan_fields.cpp")
    # lldb -b stops at a failing -o command; a sourced file with -e false goes on
    commands = tmp_path / "commands.lldb"
    commands.write_text("\n".join(expected) + "\n")
    result = run(scan_fields, ["frame variable first", "command source -e false %s" % commands])
    assert "Traceback" not in result.stdout + result.stderr
    errors = [line[len("error: "):] for line in result.stderr.splitlines()
              if line.startswith("error: ")]
    check_scan_expectations(expected, result.output, errors)
    assert lldb_harness.value_line(result.first("frame variable first")) == \
        "first = " + dict(lldb_harness.support.expectations("scan_fields.cpp"))["first"]
