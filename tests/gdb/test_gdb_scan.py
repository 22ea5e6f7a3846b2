"""GDB: `matrix scan` on every container form, with numpy and with numpy hidden, garbage
containers, `matrix diff`, `$matrix_count_nonfinite`, on tests/fixtures/scan.cpp."""

import re

import pytest

from gdb_harness import NO_TRACEBACK, gdb13, run, support
from scan_fixture import (CONTAINER_SCANS, HIDDEN, Report, check_container_scans,
                          check_interrupted, check_scan_expectations, interrupt_after_progress,
                          planted, scan_expectations)


@pytest.fixture(scope="session")
def scan_program():
    return support.build("scan.cpp")


@pytest.fixture(scope="session")
def scan_fields():
    return support.build("scan_fields.cpp")


@pytest.fixture(scope="session")
def scan_program_libcxx():
    if not support.have("clang++"):
        pytest.skip("clang++ not installed")
    # a compiler that is there but cannot build the fixture is a failure, not a skip
    return support.build("scan.cpp", "clang++", ("-g", "-O0", "-stdlib=libc++"))


def _scans(gdb, program, commands, env=None, size=None, timeout=300):
    stop = ["break stop_here", "run" if size is None else "run %d" % size, "up"]
    lines, errors = run(gdb, program, stop + commands, env=env, timeout=timeout)
    assert not NO_TRACEBACK.search(errors), errors
    reports, current = [], None
    for line in lines:
        if line.startswith("matrix scan ") or line.startswith("<matrix:"):
            current = [line]
            reports.append(current)
        elif current is not None:
            current.append(line)
    return reports, lines, errors


@pytest.mark.parametrize("env", [None, HIDDEN], ids=["numpy", "no-numpy"])
def test_planted_anomalies_at_their_indices(gdb, scan_program, env):
    reports, _, _ = _scans(gdb, scan_program, ["matrix scan big", "matrix scan big --limit 1"],
                           env)
    report = Report(reports[0])
    for name, indices in planted(1000).items():
        assert report.indices(name) == indices, name
    assert report.counts == {"affine": 997, "degenerate": 1, "projective": 1, "non-finite": 1,
                             "unreadable": 0, "perspective": 1, "mirrored": 2, "sheared": 1,
                             "non-uniform-scale": 1, "gimbal-lock": 0}
    assert report.examples["non-finite"] == [(17, "non-finite: nan at [5] (row 1, column 1)")]
    assert report.examples["degenerate"] == [
        (123, "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(2, 0, 2) degenerate")]
    assert report.examples["mirrored"][0] == (
        400, "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, -1) mirrored")
    if env is None and gdb == gdb13():  # Debian's GDB embeds /usr/bin/python3: python3-numpy
        assert re.search(r", numpy \d+\.\d+", report.header), report.header
    elif env is None:  # GDB 18 from the wheel: whichever its Python has, said in the report
        assert ", numpy " in report.header or "pure-Python scan" in report.lines[1]
    else:
        assert report.lines[1].startswith("numpy is not importable in this debugger's Python")
        assert report.lines[1].endswith("pure-Python scan")
    limited = Report(reports[1])
    assert limited.indices("mirrored") == [400]
    assert "  ... 1 more: matrix scan big --list mirrored" in limited.lines
    assert "  rotation[xyz]  min (0°, 0°, 0°)  max (10°, 0°, 89°)" in report.lines


@pytest.mark.parametrize("env", [None, HIDDEN], ids=["numpy", "no-numpy"])
def test_a_million_elements(scan_program, env):
    gdb = gdb13()  # one GDB: the pure-Python path takes a while on a million
    if not gdb:
        pytest.skip("no gdb on PATH")
    size = 1000000
    reports, _, errors = _scans(gdb, scan_program, ["matrix scan big"], env, size=size,
                                timeout=900)
    report = Report(reports[0])
    for name, indices in planted(size).items():
        assert report.indices(name) == indices, name
    assert report.counts["affine"] == size - 3
    if env is not None:  # progress, on a scan this long
        assert re.search(r"matrix scan: \d+ of 1000000 elements", errors)


def test_every_container_form(gdb, scan_program):
    commands = list(CONTAINER_SCANS) + ["matrix scan *pointer@12"]
    reports, _, _ = _scans(gdb, scan_program, commands)
    found = [Report(lines) for lines in reports]
    assert len(found) == len(commands)
    check_container_scans(found[:-1])
    pointer, at = found[CONTAINER_SCANS.index("matrix scan pointer --count 12")], found[-1]
    for scanned in (pointer, at):  # GDB names the element type by its typedef
        assert scanned.header.split(": ")[1].startswith("12 elements of glm::mat4")
    assert at.indices("degenerate") == [10]


def test_libcxx_vectors(gdb, scan_program_libcxx):
    reports, _, _ = _scans(gdb, scan_program_libcxx, ["matrix scan big",
                                                      "matrix scan nodes --field local"])
    assert Report(reports[0]).indices("mirrored") == [400, 997]
    assert Report(reports[1]).indices("mirrored") == [5]


def test_list_every_element_of_a_kind(gdb, scan_program):
    reports, _, _ = _scans(gdb, scan_program, ["matrix scan big --list mirrored --limit 0",
                                               "matrix scan array --list all"])
    listed = Report(reports[0])
    assert listed.examples["--list mirrored"] == [
        (400, "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, -1) mirrored"),
        (997, "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(-1, 1, 1) mirrored")]
    assert listed.indices("--list mirrored") == [400, 997]
    assert Report(reports[1]).indices("--list all") == list(range(64))


@pytest.mark.parametrize("env", [None, HIDDEN], ids=["numpy", "no-numpy"])
def test_garbage_containers_give_one_line(gdb, scan_program, env):
    reports, lines, _ = _scans(gdb, scan_program, [
        "print first_unreadable", "matrix scan dangling", "matrix scan backwards",
        "matrix scan huge", "matrix scan null_data"], env)
    first = int([line for line in lines if line.startswith("$1 = ")][0].split()[-1])
    dangling = Report(reports[0])
    assert dangling.counts["unreadable"] == 20000 - first
    assert dangling.counts["affine"] == first
    assert dangling.examples["unreadable"][0][0] == first
    assert dangling.examples["unreadable"][0][1].startswith("cannot read 64 bytes at 0x")
    assert [r[0] for r in reports[1:]] == [
        "<matrix: begin is after end (-10 elements)>",
        "<matrix: size 1000000000000 is not plausible (64000000000000 bytes)>",
        "<matrix: null data pointer with 5 elements>"]
    assert all(len(r) == 1 for r in reports[1:])


def test_held_out_scene(gdb, scan_program):
    reports, lines, _ = _scans(gdb, scan_program, ["print held_out", "matrix scan scene"])
    indices = [int(n) for n in re.findall(r"-?\d+", lines[[i for i, line in enumerate(lines)
                                                           if line.startswith("$1 = ")][0]][5:])]
    report = Report(reports[0])
    kinds = ("non-finite", "degenerate", "mirrored", "sheared", "perspective",
             "non-uniform-scale")
    for kind, index in zip(kinds, indices):
        assert index in report.indices(kind), (kind, index, report.lines)
    assert report.counts["affine"] == 6000 - 3  # the NaN, the degenerate, the perspective


def test_bad_arguments_are_one_line_errors(gdb, scan_program):
    _, lines, errors = _scans(gdb, scan_program, [
        "matrix scan before", "matrix scan nodes", "matrix scan pointer",
        "matrix scan nodes --field nope", "matrix scan big --list wobbly", "matrix scan"])
    assert "matrix scan: glm::mat4 is no array, std::array, std::vector or pointer" in errors
    assert "matrix scan: element type Node is no matrix type (see `help matrix`, " \
           "`matrix register`; --field MEMBER picks a member)" in errors
    assert "matrix scan: glm::mat4 * is a pointer: give the element count with --count N" in \
        errors
    assert "matrix scan: Node has no member nope" in errors
    assert "--list takes one of" in errors
    assert "usage: matrix scan EXPR" in errors


def test_diff_of_expressions_and_history_values(gdb, scan_program):
    _, lines, errors = _scans(gdb, scan_program, [
        "matrix diff before after", "print before", "print after", "matrix diff $1 $2",
        "matrix diff eigen_before eigen_after", "matrix diff before bases[0]"])
    text = "\n".join(lines)
    assert "  after*before^-1 (parent frame): T=(5, 0, 0) R[xyz]=(0°, 0°, 20°) " \
           "S=(1, 1, 1)" in lines
    assert "  $2*$1^-1 (parent frame):   T=(5, 0, 0) R[xyz]=(0°, 0°, 20°) S=(1, 1, 1)" in lines
    assert "20° about (0, 0, 1)" in text
    assert "  eigen_after*eigen_before^-1 (parent frame): T=(0, 1, 0) R[xyz]=(0°, 0°, 0°) " \
           "S=(1, 1, 1)" in lines
    assert "<matrix: before is 4x4 and bases[0] is 3x3: no diff between different shapes>" in \
        lines


def test_count_nonfinite(gdb, scan_program):
    _, lines, errors = _scans(gdb, scan_program, [
        "print $matrix_count_nonfinite(big)", "print $matrix_count_nonfinite(big, 17)",
        "print $matrix_count_nonfinite(pointer, 64)", "print $matrix_count_nonfinite(dangling)",
        "print first_unreadable", "print $matrix_count_nonfinite(pointer)"])
    values = [line.split(" = ")[1] for line in lines if line.startswith("$")]
    assert values[:3] == ["1", "0", "0"]
    assert int(values[3]) == 20000 - int(values[4])
    assert "$matrix_count_nonfinite: glm::mat4 * is a pointer: give the element count" in errors


def test_status_reports_numpy_in_gdbs_python(gdb):
    import subprocess
    import matrix_install as install
    _, python, _, _ = install.probe_gdb(gdb)
    if gdb == gdb13():  # Debian's GDB embeds /usr/bin/python3: ask that Python directly
        version = subprocess.run(["/usr/bin/python3", "-c", "import numpy; print(numpy."
                                  "__version__)"], capture_output=True, text=True).stdout.strip()
        assert version and python.endswith("; numpy " + version), python
    else:
        assert re.match(r"3\.\d+\.\d+; (numpy \d|no numpy \()", python), python


def test_readme_transcript_is_real(scan_program):
    import os
    gdb = gdb13()
    if not gdb:
        pytest.skip("no gdb on PATH")
    with open(os.path.join(support.ROOT, "README.md"), encoding="utf-8") as handle:
        block = handle.read().split("<!-- scan-transcript -->", 1)[1].split("```", 2)[1]
    expected = []
    for line in block.strip().splitlines():
        if line.startswith("(gdb) "):
            expected.append((line[6:], []))
        else:
            expected[-1][1].append(line)
    commands = []
    for command, _ in expected:
        commands += ["echo @@@\\n", command]
    lines, errors = run(gdb, scan_program, ["break stop_here", "run", "up"] + commands)
    assert not NO_TRACEBACK.search(errors), errors
    text = "\n".join(lines)
    outputs = [part.strip("\n").splitlines() for part in text.split("@@@\n")[1:]]

    def version_free(lines):
        return [re.sub(r"numpy \d+(\.\d+)+", "numpy N", line) for line in lines]
    assert len(outputs) == len(expected)
    for (command, want), got in zip(expected, outputs):
        assert version_free(got) == version_free(want), command


def test_ctrl_c_keeps_what_was_scanned(scan_program):
    """SIGINT to GDB during a long (pure-Python) scan: the report of what was scanned."""
    from gdb_harness import LOAD, environment
    gdb = gdb13()
    if not gdb:
        pytest.skip("no gdb on PATH")
    arguments = [gdb, "-nx", "-batch", "-iex", "set debuginfod enabled off", "-iex",
                 "source " + LOAD, "-ex", "break stop_here", "-ex", "run 1000000", "-ex", "up",
                 "-ex", "matrix scan big", "-ex", "echo still here\\n", scan_program]
    out, errors = interrupt_after_progress(arguments, environment(HIDDEN))
    lines = out.splitlines()
    check_interrupted(Report(lines), out, 1000000)
    assert "still here" in lines  # GDB went on with the next command
    assert not NO_TRACEBACK.search(errors)


def test_fields_in_anonymous_members_and_the_messages(gdb, scan_fields):
    """tests/fixtures/scan_fields.cpp's `// scan:` lines: --field finds members of anonymous
    structs and unions, and the errors read as LLDB's do."""
    expected = scan_expectations("scan_fields.cpp")
    commands = ["print first"]
    for command in expected:
        commands += ["echo @@@ %s\\n" % command, command]
    lines, errors = run(gdb, scan_fields, ["break stop_here", "run", "up"] + commands)
    assert not NO_TRACEBACK.search(errors), errors
    sections, current = {}, None
    for line in lines:
        if line.startswith("@@@ "):
            current = sections[line[4:]] = []
        elif current is not None:
            current.append(line)
    check_scan_expectations(expected, sections.__getitem__, errors.splitlines())
    assert "$1 = " + dict(support.expectations("scan_fields.cpp"))["first"] in lines
