"""VS Code with lldb-dap: Debian's lldb-vscode-16 (lldb-dap before its rename) over stdio.

The same sequence VS Code sends: initialize, launch with initCommands,
wait for initialized, setBreakpoints, configurationDone, stopped,
stackTrace, scopes, variables -- then expanding a matrix, and evaluate in
the watch and hover contexts.
"""

import os
import shutil

import pytest

import lldb_harness
from lldb_harness import support

import dap_client
import libraries
from debugger_common import readout

WORLD = dict(support.expectations())["world"]
PARTS = {"translation": ["1", "2", "3"], "rotation": ["0", "0", "30"], "scale": ["2", "3", "4"]}
# what GDB's children show (tests/gdb/test_gdb_ide.py), from the same part numbers
PART_TEXTS = {"translation": "(1, 2, 3)", "rotation": "(0°, 0°, 30°)", "scale": "(2, 3, 4)"}

pytestmark = pytest.mark.skipif(shutil.which(lldb_harness.LLDB_VSCODE) is None,
                                reason="lldb-vscode-16 not found (apt-get install lldb-16)")


@pytest.fixture(scope="module")
def session(matrices):
    """Stopped in main's frame after stop_here() returns: the matrices' own frame."""
    yield from _session(matrices, "matrices.cpp", ["matrix register " + lldb_harness.USER_TYPE])


def _session(program, fixture, commands):
    """(client, frame id, {name: variable}) stopped at ``fixture``'s stop_here() call."""
    client = dap_client.DapClient([lldb_harness.LLDB_VSCODE], cwd=lldb_harness.ROOT,
                                  env=lldb_harness.environment())
    try:
        client.request("initialize", {"clientID": "vscode", "adapterID": "lldb-dap",
                                      "linesStartAt1": True, "columnsStartAt1": True,
                                      "pathFormat": "path", "supportsVariableType": True})
        launch = client.send("launch", {"program": program, "cwd": lldb_harness.ROOT,
                                        "initCommands": [lldb_harness.IMPORT] + list(commands)})
        client.event("initialized")
        source = os.path.join(support.FIXTURES, fixture)
        line = lldb_harness.fixture_line(fixture, "    stop_here();")
        breakpoints = client.request("setBreakpoints", {"source": {"path": source},
                                                        "breakpoints": [{"line": line}]})
        assert breakpoints["breakpoints"][0]["verified"], breakpoints
        client.request("configurationDone")
        client.response(launch)
        client.event("stopped", timeout=120)
        threads = client.request("threads")["threads"]
        frames = client.request("stackTrace", {"threadId": threads[0]["id"]})["stackFrames"]
        assert frames[0]["name"] == "main"
        scopes = client.request("scopes", {"frameId": frames[0]["id"]})["scopes"]
        local = next(scope for scope in scopes if scope["name"].lower().startswith("local"))
        variables = client.request("variables", {
            "variablesReference": local["variablesReference"]})["variables"]
        yield client, frames[0]["id"], {variable["name"]: variable for variable in variables}
    finally:
        client.close()


def test_a_matrix_local_shows_the_summary(session):
    _, _, variables = session
    # lldb-vscode 16 writes value + " " + summary; a struct has no value (later lldb-dap
    # releases write the summary alone; the VS Code extension drops the space: tests/vscode)
    assert variables["world"]["value"] == " " + WORLD
    assert variables["world"]["variablesReference"] > 0


def test_every_catalog_type_shows_its_summary(session):
    _, _, variables = session
    for name, expected in support.expectations():
        assert variables[name]["value"].strip() == expected, name


def test_expanding_shows_the_parts_with_values(session):
    client, _, variables = session
    children = client.request("variables", {
        "variablesReference": variables["world"]["variablesReference"]})["variables"]
    names = [child["name"] for child in children]
    assert names == ["translation", "rotation", "scale", "quaternion", "row0", "row1", "row2",
                     "row3"]
    for child in children[:3]:
        # lldb-vscode 16 writes " " + summary for a value that has none of its own
        assert child["value"] == " " + PART_TEXTS[child["name"]], child
        assert child["variablesReference"] > 0
        numbers = client.request("variables", {
            "variablesReference": child["variablesReference"]})["variables"]
        assert [number["name"] for number in numbers] == ["[0]", "[1]", "[2]"]
        assert [number["value"] for number in numbers] == PARTS[child["name"]]
    for child in children[3:]:
        # float[4]: LLDB's own one-line text for it, its numbers in float precision
        numbers = child["value"].strip()[1:-1].split(", ")
        assert len(numbers) == 4 and all(float(number) == float(number) for number in numbers)


def test_watch_and_hover_give_the_same_summary(session):
    client, frame, _ = session
    for context in ("watch", "hover"):
        body = client.request("evaluate", {"expression": "world", "frameId": frame,
                                           "context": context})
        assert body["result"].strip() == WORLD, context
        assert body["variablesReference"] > 0


def test_no_traceback_reaches_the_debug_console(session):
    client, _, _ = session
    for output in client.events("output"):
        assert "Traceback" not in output.get("output", ""), output
        assert output.get("category") != "stderr" or "matrix" not in output.get("output", "")
    assert "Traceback" not in client.stderr


def test_the_matrix_command_runs_in_the_debug_console(session):
    client, frame, _ = session
    # lldb-vscode 16 runs a debug-console line as a command when it starts with a backtick
    body = client.request("evaluate", {"expression": "`matrix world", "frameId": frame,
                                       "context": "repl"})
    assert "  summary:     " + WORLD in body["result"].splitlines()


@pytest.fixture(scope="module")
def kinds_session():
    """user_kinds.cpp, every kind `matrix register` makes, and glm's quaternions."""
    program = support.build("user_kinds.cpp", "clang++")
    yield from _session(program, "user_kinds.cpp", libraries.USER_KINDS)


def test_every_part_of_every_kind_shows_its_numbers(kinds_session):
    """Issue 22: a quaternion's axis, angle and norm showed "float[3]", "float[1]" under
    lldb-vscode-16; GDB 18's DAP shows "(0, 0, 1)", "(30°)", "(1)"."""
    client, _, variables = kinds_session
    seen = set()
    for name in [name for name, _ in support.expectations("user_kinds.cpp")] + ["q", "f"]:
        children = client.request("variables", {
            "variablesReference": variables[name]["variablesReference"]})["variables"]
        assert children, name
        for child in children:
            part = child["name"]
            assert part in readout.PART_NAMES or part.startswith("row"), (name, child)
            text = child["value"].strip()
            # "(0.1, 0.2, 0.3)", "(30°)": numbers, never the array's type name
            assert text.startswith("(") and text.endswith(")") and "[" not in text, (name, child)
            numbers = text[1:-1].replace("°", "").split(", ")
            assert all(float(number) == float(number) for number in numbers), (name, child)
            seen.add(part)
    assert {"axis", "angle", "norm", "quaternion", "translation", "rotation", "scale",
            "shear", "row0"} <= seen
    axis_and_angle = {child["name"]: child["value"].strip() for child in client.request(
        "variables", {"variablesReference": variables["q"]["variablesReference"]})["variables"]}
    assert axis_and_angle["norm"] == "(1)"
    assert axis_and_angle["angle"].endswith("°)")
