"""Real debugging sessions in LLDB: a core of a process that is still running, remote
targets, a server killed mid-scan, partly optimized-out values, incomplete types."""

import re
import subprocess
import sys

import pytest

import lldb_harness
import sessions_fixture
from scan_fixture import Report
from sessions_fixture import (CORE_NUMBERS, KEPT_OUT, declared_only,  # noqa: F401 (fixtures)
                              partly_optimized, reader, sessions)


def test_a_core_of_a_running_process_reads_the_core(sessions, tmp_path):
    """gcore leaves the process running with the core's pid and executable, and it changes
    its numbers: the scan reports the core's, and the pages the core lacks as unreadable."""
    with sessions_fixture.core_of_a_running_process(sessions, tmp_path) as (core, _):
        run = lldb_harness.run(sessions, ["matrix scan live", KEPT_OUT], core=core, up=False)
    run.assert_clean()
    live = run.output("matrix scan live")
    assert reader(live) == "reader: SBProcess.ReadMemory (core file)"
    assert CORE_NUMBERS in live
    report = Report(run.output(KEPT_OUT))
    assert reader(report.lines) == "reader: SBProcess.ReadMemory (core file)"
    assert report.counts["unreadable"] == sessions_fixture.KEPT_COUNT
    assert report.counts["affine"] == 0


def test_a_live_local_process_reads_proc_mem(sessions):
    run = lldb_harness.run(sessions, ["matrix scan live"], up=True)
    run.assert_clean()
    line = reader(run.output("matrix scan live"))
    assert re.match(r"reader: /proc/(\d+)/mem \(live process \1 on this host\)$", line), line


def _lldb_server():
    server = lldb_harness.lldb_server()
    if server is None:
        pytest.skip("no lldb-server-16 (apt-get install lldb-16)")
    return server


def _remote_server(sessions, size):
    port = sessions_fixture.free_port()
    arguments = _lldb_server() + ["gdbserver", "127.0.0.1:%d" % port, "--", sessions,
                                  str(size)]
    return port, sessions_fixture.started(arguments, stdout=subprocess.DEVNULL,
                                          stderr=subprocess.DEVNULL)


def test_an_lldb_server_we_did_not_start_reads_through_lldb(sessions):
    port, server = _remote_server(sessions, 4096)
    with server as process:
        sessions_fixture.wait_listening(port)
        sessions_fixture.remember_below(process)
        run = lldb_harness.run(sessions, ["matrix scan live", "process kill"], stop=None, before=[
            "gdb-remote 127.0.0.1:%d" % port, "breakpoint set -n stop_here", "continue"])
    run.assert_clean()
    live = run.output("matrix scan live")
    assert re.match(r"reader: SBProcess\.ReadMemory \(remote target: pid \d+ is not traced by "
                    r"an lldb-server this LLDB started\)$", reader(live)), live
    assert CORE_NUMBERS in live


def _scan_cut(sessions, tmp_path, size, kill):
    """`matrix scan live` over lldb-server behind tests/cut_connection.py, which SIGKILLs
    ``kill`` ("server" or "inferior") once the server has sent CUT_AFTER bytes; the
    report's "stopped: " line."""
    port, server = _remote_server(sessions, size)
    with server as process:
        sessions_fixture.wait_listening(port)
        sessions_fixture.remember_below(process)
        cut_port = sessions_fixture.free_port()
        proxy = sessions_fixture.started(
            [sys.executable, sessions_fixture.CUT_CONNECTION, "--after",
             str(sessions_fixture.CUT_AFTER), "--kill", kill, "--listen", str(cut_port),
             "--connect", str(port), "--server-pid", str(process.pid)])
        with proxy:
            sessions_fixture.wait_listening(cut_port)
            arguments = [lldb_harness.LLDB, "--no-lldbinit", "-b", "-o", lldb_harness.IMPORT,
                         "-o", "gdb-remote 127.0.0.1:%d" % cut_port,
                         "-o", "breakpoint set -n stop_here", "-o", "continue", "-o", "up",
                         "-o", "matrix scan live", "-o", "script print('after')", sessions]
            finished = subprocess.run(arguments, capture_output=True, text=True, timeout=240,
                                      env=lldb_harness.environment(), cwd=str(tmp_path))
            out, errors = finished.stdout, finished.stderr
    run = lldb_harness.Run(out, errors)
    assert "Traceback" not in out + errors
    lines = run.output("matrix scan live")
    stopped = [line for line in lines if line.startswith("stopped: ")]
    assert len(stopped) == 1, lines
    match = re.match(r"stopped: lost connection to the process \(failed to send packet: .*\); "
                     r"the counts cover elements 0 to (\d+) \((\d+) of %d\)$" % size, stopped[0])
    assert match, stopped[0]
    assert 0 < int(match.group(2)) < size
    assert Report(lines).counts["affine"] == int(match.group(2))
    assert Report(lines).counts["unreadable"] == 0
    assert run.output("script print('after')") == ["after"]


def test_a_server_killed_mid_scan_stops_the_scan(sessions, tmp_path):
    _scan_cut(sessions, tmp_path, 400000, "server")


def test_a_process_killed_mid_scan_stops_the_scan(sessions, tmp_path):
    """lldb-server gdbserver exits with its inferior: LLDB 16 and 23 keep the process
    `stopped`, and only the read that fails says the connection is gone."""
    _scan_cut(sessions, tmp_path, 400000, "inferior")


def test_a_partly_optimized_out_matrix(partly_optimized):
    """LLDB shows empty DWARF pieces as zeros (also with --raw); the formatters read the
    variable's location (`image lookup -v`) and say optimized out, as GDB does."""
    commands = ["frame variable partly kept held", "v partly", "matrix partly",
                "matrix held.matrix", "expr partly"]
    run = lldb_harness.run(partly_optimized, commands)
    run.assert_clean()
    assert run.output("frame variable partly kept held") == [
        "(glm::mat4) partly = <matrix: optimized out>",
        "(glm::mat4) kept = T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)",
        "(Holder) held = (id = 5, matrix = <matrix: optimized out>)"]
    assert run.output("v partly") == ["(glm::mat4) partly = <matrix: optimized out>"]
    assert run.output("matrix partly") == ["<matrix: optimized out>"]
    assert run.output("matrix held.matrix") == ["<matrix: optimized out>"]
    # the known limit (README): an expression's result variable is a copy of LLDB's
    # zero-filled bytes with no location left to ask, and reads as those zeros
    copied = run.first("expr partly")
    assert copied.startswith("(glm::mat4) $0 = T=(") and "R[xyz]=(0°, 0°, 0°)" in copied, copied


def test_reading_a_location_as_lldb_prints_it():
    """locations.py over the text `image lookup -v` prints, in LLDB's own Python."""
    script = "; ".join([
        "import sys", "sys.path.insert(0, %r)" % lldb_harness.ROOT,
        "from lldb_formatters import locations as l",
        "print(l.empty_pieces('DW_OP_constu 0x3f3504f3, DW_OP_stack_value, DW_OP_piece 0x4, "
        "DW_OP_piece 0x10, DW_OP_reg17 XMM0, DW_OP_piece 0x4'))",
        "print(l.empty_pieces('DW_OP_reg17 XMM0, DW_OP_bit_piece 0x4 0x0'))",
        "print(l.empty_pieces('DW_OP_fbreg -72'))",
        "print(l.location_at('[0x10, 0x20) -> DW_OP_reg0 RAX, [0x20, 0x30) -> DW_OP_piece 0x8, "
        "DW_OP_reg1 RDX, DW_OP_piece 0x8', 0x24))",
        "print(l.location_at('[0x10, 0x20) -> DW_OP_reg0 RAX', 0x30))",
        "print(l.location_at('<empty>', 0x30))"])
    completed = subprocess.run([lldb_harness.LLDB, "--no-lldbinit", "-b", "-o",
                                "script " + script], capture_output=True, text=True,
                               timeout=120, env=lldb_harness.environment())
    assert completed.stdout.splitlines()[-6:] == [
        "[(4, 20)]", "None", "[]", "DW_OP_piece 0x8, DW_OP_reg1 RDX, DW_OP_piece 0x8", "None",
        "None"], completed.stdout + completed.stderr


def test_a_type_only_declared_says_so_everywhere(declared_only):
    """The producer is read from the module's .debug_str (LLDB has no producer API); without
    libosg loaded the catalog's size of OpenSceneGraph's osg::Matrixf is not taken."""
    program, marker = declared_only
    commands = ["frame variable bones", "matrix scan bones --count 64", "matrix bones",
                "matrix diff bones bones"]
    run = lldb_harness.run(program, commands)
    run.assert_clean()
    assert run.output("frame variable bones") == [
        "(osg::Matrixf *) ::bones = 0x%s %s" % (
            run.first("frame variable bones").split(" 0x")[1].split()[0], marker)]
    assert run.output("matrix scan bones --count 64") == [marker]
    assert run.output("matrix bones") == [marker]
    assert run.output("matrix diff bones bones") == ["bones: " + marker]


@pytest.mark.skipif(not lldb_harness.support.have(lldb_harness.LLDB_VSCODE),
                    reason="lldb-vscode-16 not found (apt-get install lldb-16)")
def test_a_partly_optimized_out_matrix_in_the_ide(partly_optimized):
    """lldb-vscode's Variables view (the location is read from inside the adapter too)."""
    import os
    import dap_client
    client = dap_client.DapClient([lldb_harness.LLDB_VSCODE], cwd=lldb_harness.ROOT,
                                  env=lldb_harness.environment())
    try:
        client.request("initialize", {"clientID": "vscode", "adapterID": "lldb-dap",
                                      "linesStartAt1": True, "pathFormat": "path"})
        launch = client.send("launch", {"program": partly_optimized, "cwd": lldb_harness.ROOT,
                                        "initCommands": [lldb_harness.IMPORT]})
        client.event("initialized")
        source = "partly_optimized.cpp"
        client.request("setBreakpoints", {
            "source": {"path": os.path.join(lldb_harness.support.FIXTURES, source)},
            "breakpoints": [{"line": lldb_harness.fixture_line(source, "// break here")}]})
        client.request("configurationDone")
        client.response(launch)
        client.event("stopped", timeout=120)
        thread = client.request("threads")["threads"][0]["id"]
        frame = client.request("stackTrace", {"threadId": thread})["stackFrames"][0]
        scopes = client.request("scopes", {"frameId": frame["id"]})["scopes"]
        local = next(scope for scope in scopes if scope["name"].lower().startswith("local"))
        shown = {variable["name"]: variable["value"].strip() for variable in client.request(
            "variables", {"variablesReference": local["variablesReference"]})["variables"]}
    finally:
        client.close()
    assert shown["partly"] == "<matrix: optimized out>", shown
    assert shown["kept"] == "T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)", shown
