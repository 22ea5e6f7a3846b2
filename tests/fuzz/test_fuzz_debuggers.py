"""Random-byte and random-number matrices of every catalog kind, in GDB 13 and 18 (command
line, GDB/MI, DAP) and LLDB 16 (command line, lldb-vscode): every value shows a summary, a
marker, or the debugger's own output -- never a traceback -- and both debuggers agree.

tests/fixtures/fuzz.cpp fills one value of each kind from the seed it is run with.
"""

import os
import re
import shutil

import pytest

import random

from fuzzing import registration_line, scaled, seed

import dap_client
import gdb_harness
import lldb_harness
from gdb_clients import MI

support = gdb_harness.support
MATRICES = ["f_glm4", "f_glm4d", "f_glm3", "f_glm3d", "f_eigen4", "f_eigen4r", "f_eigen3",
            "f_affine", "f_compact", "f_isometry", "f_projective", "f_d3d", "f_d3dx", "f_xm",
            "f_xmm", "f_unreal", "f_unreal_d", "f_qt", "f_user"]
ARRAYS = ["f_array", "f_grid"]  # a transform's summary, or the debugger's own numbers
REGISTER = "matrix register ^FuzzUser$ --offset 8 --scalar double"
_NUMBER = r"-?(?:[0-9.]+(?:e[-+]?\d+)?|nan|inf)"
_ANGLE = _NUMBER + "(?:°|deg)"
_TRIPLE = r"\(%s, %s, %s\)"
SUMMARY = re.compile(
    r"^(?:T=%s )?R\[[xyzXYZ]{3}\]=%s S=%s(?: mirrored)?(?: shear=%s)?(?: gimbal-lock)?"
    r"(?: degenerate)?(?: w=%s)?$" % (_TRIPLE % ((_NUMBER,) * 3), _TRIPLE % ((_ANGLE,) * 3),
                                      _TRIPLE % ((_NUMBER,) * 3), _TRIPLE % ((_NUMBER,) * 3),
                                      _NUMBER)
    + r"|^perspective .*\)$|^projective: bottom row .*, not \(0, 0, 0, 1\)$"
    r"|^non-finite: -?(?:nan|inf) at \[\d+\] \(row \d, column \d\)$"
    # the markers there are; a Python error's text in one is a finding
    r"|^<matrix: (?:cannot read \d+ bytes at 0x[0-9a-f]+|optimized out|not a transform"
    r"|\d+ bytes where \d+ are needed)>$")
SEEDS = [seed() + index for index in range(scaled(3))]


def _shown(text):
    return SUMMARY.match(text) is not None


@pytest.fixture(scope="module")
def fuzz_program():
    return support.build("fuzz.cpp")


def _gdb_values(gdb, program, run_seed, env=None, array_modes=()):
    """{expression: the text `print` shows}; then, per mode of ``array_modes``, the arrays
    again after `set matrix arrays MODE`, as "f_array/MODE"."""
    expressions = MATRICES + ARRAYS + ["f_pointer"]
    commands = ["print " + expression for expression in expressions]
    names = list(expressions)
    for mode in array_modes:
        commands += ["set matrix arrays " + mode] + ["print " + name for name in ARRAYS]
        names += [name + "/" + mode for name in ARRAYS]
    lines, errors = gdb_harness.run(gdb, program, [
        REGISTER, "set print repeats unlimited", "break stop_here", "run %d" % run_seed,
        "up"] + commands, env=env, timeout=120)
    shown = gdb_harness.history(lines)
    assert not gdb_harness.NO_TRACEBACK.search(errors), (run_seed, errors)
    return {name: shown.get(index + 1) for index, name in enumerate(names)}


def _raw_numbers(text):
    """The numbers of GDB's own `{...}` text of an array (nan(0x...) and inf included)."""
    numbers = []
    for word in re.split(r"[{}, ]+", text):
        if word:
            numbers.append(float("nan") if "nan" in word else float(word))
    return numbers


def _affine_bottom_row(numbers):
    """An independent reading of "the numbers form a transform": the bottom row (0, 0, 0, 1),
    column-major or row-major, to float32's rounding."""
    return any(all(abs(value - wanted) <= 1e-5 for value, wanted in zip(row, (0, 0, 0, 1)))
               for row in ((numbers[3], numbers[7], numbers[11], numbers[15]), numbers[12:16]))


@pytest.mark.parametrize("run_seed", SEEDS)
def test_gdb_prints_every_kind(gdb, fuzz_program, run_seed):
    values = _gdb_values(gdb, fuzz_program, run_seed, array_modes=("off", "on"))
    for name in MATRICES:
        assert values[name] is not None and _shown(values[name]), (run_seed, name, values[name])
    for name in ARRAYS:
        raw = values[name + "/off"]  # the debugger's own numbers
        numbers = _raw_numbers(raw)
        assert len(numbers) == 16, (run_seed, name, raw)
        # arrays on: the printers always apply, and show a summary or a marker
        assert _shown(values[name + "/on"]), (run_seed, name, values)
        if _affine_bottom_row(numbers):  # auto: a transform is shown as one
            assert _shown(values[name]), (run_seed, name, values)
        else:  # else a summary, or exactly the debugger's own numbers
            assert _shown(values[name]) or values[name] == raw, (run_seed, name, values)


def test_gdb_under_the_c_locale(gdb, fuzz_program):
    values = _gdb_values(gdb, fuzz_program, SEEDS[0], env={"LC_ALL": "C", "LANG": "C"})
    for name in MATRICES:
        assert _shown(values[name]) and "°" not in values[name], (name, values[name])


@pytest.mark.parametrize("run_seed", SEEDS)
def test_lldb_prints_every_kind_as_gdb_does(fuzz_program, run_seed):
    if not lldb_harness.have_lldb():
        pytest.skip(lldb_harness.SKIP_REASON)
    expected = _gdb_values(gdb_harness.gdb13(), fuzz_program, run_seed)
    lines = lldb_harness.run(fuzz_program, ["frame variable " + name for name in MATRICES],
                             before=[REGISTER, "settings set target.run-args %d" % run_seed],
                             timeout=120)
    assert not lldb_harness.NO_TRACEBACK.search(lines.stdout + lines.stderr), run_seed
    for name in MATRICES:
        shown = lldb_harness.value_line(lines.first("frame variable " + name))
        assert shown == "%s = %s" % (name, expected[name]), (run_seed, name)


@pytest.mark.parametrize("run_seed", SEEDS)
def test_gdb_mi_creates_lists_and_updates_every_kind(gdb, fuzz_program, run_seed):
    session = MI(gdb)
    try:
        for command in ["-enable-pretty-printing",
                        '-interpreter-exec console "source %s"' % gdb_harness.LOAD,
                        '-interpreter-exec console "%s"' % REGISTER,
                        "-file-exec-and-symbols " + fuzz_program, "-exec-arguments %d" % run_seed,
                        "-break-insert -f stop_here"]:
            assert session.send(command)[0] == "done", (command, session.log[-3:])
        assert session.send("-exec-run")[0] == "running"
        thread = session.wait_for("*stopped")["thread-id"]
        for name in MATRICES + ARRAYS + ["f_pointer", "*f_pointer"]:
            result_class, varobj = session.send('-var-create --thread %s --frame 1 - * "%s"'
                                                % (thread, name))
            if name == "*f_pointer" and result_class == "error":
                continue  # a wild pointer: GDB cannot read the value at all
            assert result_class == "done", (run_seed, name, varobj)
            if name in MATRICES:  # the printers' summary or marker, never GDB's "{...}"
                assert _shown(varobj["value"]), (run_seed, name, varobj)
            if varobj.get("numchild", "0") != "0" or varobj.get("dynamic") == "1":
                result_class, listing = session.send("-var-list-children --simple-values %s 0 "
                                                     "1000" % varobj["name"])
                assert result_class == "done", (run_seed, name, listing)
        assert session.send("-var-update --all-values *")[0] == "done"
        assert session.send('-interpreter-exec console "set matrix arrays on"')[0] == "done"
        for name in ARRAYS:  # arrays on: the printers apply to every plain array
            result_class, varobj = session.send('-var-create --thread %s --frame 1 - * "%s"'
                                                % (thread, name))
            assert result_class == "done" and _shown(varobj["value"]), (run_seed, name, varobj)
        assert not gdb_harness.NO_TRACEBACK.search(session.console_log()), run_seed
    finally:
        session.close()


def _dap_variables(client, frame_id):
    scopes = client.request("scopes", {"frameId": frame_id})["scopes"]
    local = next(scope for scope in scopes if scope["name"].lower().startswith("local"))
    listing = client.request("variables", {"variablesReference": local["variablesReference"]})
    variables = {variable["name"]: variable for variable in listing["variables"]}
    for name in MATRICES + ARRAYS:
        reference = variables[name].get("variablesReference", 0)
        if reference:
            client.request("variables", {"variablesReference": reference})
    return variables


def _dap_session(client, program, run_seed, launch_arguments, breakpoint):
    client.request("initialize", {"clientID": "vscode", "adapterID": "fuzz", "linesStartAt1": True,
                                  "columnsStartAt1": True, "pathFormat": "path"})
    launch = client.send("launch", dict(launch_arguments, program=program, cwd=support.ROOT,
                                        args=[str(run_seed)]))
    client.event("initialized")
    breakpoint(client)
    client.request("configurationDone")
    client.response(launch)
    stopped = client.event("stopped", timeout=120)
    frames = client.request("stackTrace", {"threadId": stopped.get("threadId") or client.request(
        "threads")["threads"][0]["id"]})["stackFrames"]
    return next(frame for frame in frames if frame["name"].startswith("main"))


@pytest.mark.parametrize("run_seed", SEEDS)
def test_gdb_dap_shows_every_kind(gdb18, fuzz_program, run_seed):
    client = dap_client.DapClient(
        [gdb18, "-i", "dap", "-nx", "-iex", "set debuginfod enabled off", "-iex",
         "source " + gdb_harness.LOAD, "-iex", REGISTER], env=gdb_harness.environment())
    try:
        frame = _dap_session(client, fuzz_program, run_seed, {}, lambda c: c.request(
            "setFunctionBreakpoints", {"breakpoints": [{"name": "stop_here"}]}))
        variables = _dap_variables(client, frame["id"])
        for name in MATRICES:
            assert _shown(variables[name]["value"]), (run_seed, name, variables[name])
        assert not gdb_harness.NO_TRACEBACK.search(client.output()), run_seed
    finally:
        client.close()


@pytest.mark.parametrize("run_seed", SEEDS)
def test_lldb_vscode_shows_every_kind(fuzz_program, run_seed):
    if shutil.which(lldb_harness.LLDB_VSCODE) is None:
        pytest.skip("lldb-vscode-16 not found (apt-get install lldb-16)")
    client = dap_client.DapClient([lldb_harness.LLDB_VSCODE], cwd=support.ROOT,
                                  env=lldb_harness.environment())
    source = os.path.join(support.FIXTURES, "fuzz.cpp")
    line = lldb_harness.fixture_line("fuzz.cpp", "    stop_here();")
    try:
        frame = _dap_session(
            client, fuzz_program, run_seed,
            {"initCommands": [lldb_harness.IMPORT, REGISTER]},
            lambda c: c.request("setBreakpoints", {"source": {"path": source},
                                                   "breakpoints": [{"line": line}]}))
        variables = _dap_variables(client, frame["id"])
        for name in MATRICES:
            assert _shown(variables[name]["value"].strip()), (run_seed, name, variables[name])
        assert not lldb_harness.NO_TRACEBACK.search(client.output()), run_seed
    finally:
        client.close()


REGISTRATIONS_SEED = seed() + 3  # named in every failure of the two tests below


def _random_registrations(tmp_path):
    generator = random.Random(REGISTRATIONS_SEED)
    path = tmp_path / "types"
    # without --override-catalog, nothing in the file may change how a catalog type reads
    lines = [line for line in (registration_line(generator) for _ in range(scaled(300)))
             if b"--override-catalog" not in line]
    path.write_bytes(b"\n".join(lines + [REGISTER.encode()]))
    return str(path)


def test_gdb_with_a_random_registrations_file(gdb, fuzz_program, tmp_path):
    expected = _gdb_values(gdb, fuzz_program, SEEDS[0])
    lines, errors = gdb_harness.run(gdb, fuzz_program, [
        "break stop_here", "run %d" % SEEDS[0], "up"] +
        ["print " + name for name in MATRICES], env={
            "MATRIX_TYPES_FILE": _random_registrations(tmp_path)}, timeout=120)
    assert not gdb_harness.NO_TRACEBACK.search(errors), (REGISTRATIONS_SEED, errors)
    assert all(line.startswith("matrix: ") for line in errors.splitlines()), \
        (REGISTRATIONS_SEED, errors)
    shown = gdb_harness.history(lines)
    assert [shown.get(index + 1) for index in range(len(MATRICES))] == \
        [expected[name] for name in MATRICES], REGISTRATIONS_SEED


def test_lldb_with_a_random_registrations_file(fuzz_program, tmp_path):
    if not lldb_harness.have_lldb():
        pytest.skip(lldb_harness.SKIP_REASON)
    expected = _gdb_values(gdb_harness.gdb13(), fuzz_program, SEEDS[0])
    run = lldb_harness.run(fuzz_program, ["frame variable " + name for name in MATRICES],
                           before=["settings set target.run-args %d" % SEEDS[0]],
                           env={"MATRIX_TYPES_FILE": _random_registrations(tmp_path)},
                           timeout=120)
    assert not lldb_harness.NO_TRACEBACK.search(run.stdout + run.stderr), REGISTRATIONS_SEED
    assert all(line.startswith("matrix: ") for line in run.output(lldb_harness.IMPORT)), \
        REGISTRATIONS_SEED
    for name in MATRICES:
        assert lldb_harness.value_line(run.first("frame variable " + name)) == \
            "%s = %s" % (name, expected[name]), REGISTRATIONS_SEED
