"""Real debugging sessions in GDB 13 and 18: a core of a process that is still running,
gdbserver over a pipe (gdbserver listens on every interface whatever host it is given, so
never on a port), a server killed mid-scan, partly optimized-out values, incomplete types."""

import re
import sys

import gdb_harness
import sessions_fixture
from gdb_harness import NO_TRACEBACK, run
from scan_fixture import Report
from sessions_fixture import (CORE_NUMBERS, KEPT_OUT, declared_only,  # noqa: F401 (fixtures)
                              partly_optimized, reader, sessions)


def _after(lines, command_output_start):
    start = [i for i, line in enumerate(lines) if line.startswith(command_output_start)]
    assert start, "\n".join(lines)
    return lines[start[-1]:]


def test_a_core_of_a_running_process_reads_the_core(gdb, sessions, tmp_path):
    with sessions_fixture.core_of_a_running_process(sessions, tmp_path) as (core, _):
        lines, errors = run(gdb, sessions, ["matrix scan live", KEPT_OUT], core=core)
    assert not NO_TRACEBACK.search(errors), errors
    live = _after(lines, "matrix scan live:")
    assert reader(live[:4]) == "reader: GDB's read_memory (core file)"
    assert CORE_NUMBERS in live
    report = Report(_after(lines, "matrix scan kept_out:"))
    assert report.counts["unreadable"] == sessions_fixture.KEPT_COUNT
    assert report.counts["affine"] == 0


def _remote(sessions, size=None):
    return "target remote | %s - %s%s" % (sessions_fixture.gdbserver(), sessions,
                                          "" if size is None else " %d" % size)


def test_gdbserver_over_a_pipe_reads_through_gdb(gdb, sessions, tmp_path):
    # (in tmp_path: a gdbserver that dies at the end of the session may leave a core file)
    lines, errors = run(gdb, sessions, [_remote(sessions), "break stop_here", "continue", "up",
                                        "matrix scan live", "kill"],
                        before=["set sysroot /"], timeout=180, cwd=str(tmp_path))
    assert not NO_TRACEBACK.search(errors), errors
    live = _after(lines, "matrix scan live:")
    assert reader(live[:4]) == "reader: GDB's read_memory (remote target %s)" % (
        _remote(sessions)[len("target remote "):])
    assert CORE_NUMBERS in live


def _scan_cut(gdb, sessions, tmp_path, size, kill):
    """`matrix scan live` over gdbserver behind tests/cut_connection.py, which SIGKILLs
    ``kill`` ("server" or "inferior") once the server has sent CUT_AFTER bytes: a few hundred
    kB serve the start of the session, the scan reads 25.6 MB.  (the "stopped: " line's
    cause, the report's lines)"""
    remote = "target remote | %s %s --after %d --kill %s -- %s - %s %d" % (
        sys.executable, sessions_fixture.CUT_CONNECTION, sessions_fixture.CUT_AFTER, kill,
        sessions_fixture.gdbserver(), sessions, size)
    lines, errors = run(gdb, sessions, [remote, "break stop_here", "continue", "up",
                                        "matrix scan live", "echo after\\n", "kill"],
                        before=["set sysroot /"], timeout=240, cwd=str(tmp_path))
    out = "\n".join(lines)
    assert not NO_TRACEBACK.search(out + errors), errors
    assert "after" in lines, out[-3000:]
    lines = _after(out.splitlines(), "matrix scan live:")
    stopped = [line for line in lines if line.startswith("stopped: ")]
    assert len(stopped) == 1, out[-3000:]
    match = re.match(r"stopped: (.*); the counts cover elements 0 to (\d+) \((\d+) of %d\)$"
                     % size, stopped[0])
    assert match, stopped[0]
    report = Report(lines)
    assert 0 < int(match.group(3)) < size
    assert report.counts["affine"] == int(match.group(3))
    assert report.counts["unreadable"] == 0
    return match.group(1)


def test_a_server_killed_mid_scan_stops_the_scan(gdb, sessions, tmp_path):
    cause = _scan_cut(gdb, sessions, tmp_path, 400000, "server")
    assert "Remote connection closed" in cause or "Remote communication error" in cause, cause


def test_a_process_killed_mid_scan_under_a_server_that_stays_stops_the_scan(gdb, sessions,
                                                                            tmp_path):
    """gdbserver answers `E01` for every read once its inferior is gone, as for unmapped
    memory: the scan finds that memory which read before no longer reads."""
    cause = _scan_cut(gdb, sessions, tmp_path, 400000, "inferior")
    assert re.match(r"memory that read before no longer reads \(Cannot access memory at "
                    r"address 0x[0-9a-f]+\): the process exited or its server lost it$",
                    cause), cause


def test_a_partly_optimized_out_matrix(gdb, partly_optimized):
    lines, errors = run(gdb, partly_optimized, ["break stop_here", "run", "up", "print partly",
                                                "print kept", "print held",
                                                "matrix held.matrix", "print $matrix_finite(partly)",
                                                "print $matrix_translation(partly, 0)"])
    assert not NO_TRACEBACK.search(errors), errors
    assert gdb_harness.history(lines) == {
        1: "<matrix: optimized out>", 2: "T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)",
        3: "{id = 5, matrix = <matrix: optimized out>}", 4: "0", 5: "nan(0x8000000000000)"}
    assert lines[-3] == "<matrix: optimized out>"


def test_a_type_only_declared_says_so_everywhere(gdb, declared_only):
    """scan, diff, $matrix_* and print give one marker, with the hint for the compiler in
    the debug info (Symtab.producer), never `element size 0`; without libosg loaded the
    catalog's size of OpenSceneGraph's osg::Matrixf is not taken."""
    program, marker = declared_only
    lines, errors = run(gdb, program, ["break stop_here", "run", "up", "print *bones",
                                       "matrix scan bones --count 64",
                                       "matrix diff *bones bones[1]",
                                       "print $matrix_count_nonfinite(bones, 64)",
                                       "matrix *bones"])
    assert not NO_TRACEBACK.search(errors), errors
    assert gdb_harness.history(lines) == {1: marker}
    assert lines[-3:] == [marker, "*bones: " + marker, marker]
    assert "$matrix_count_nonfinite: " + marker in errors
