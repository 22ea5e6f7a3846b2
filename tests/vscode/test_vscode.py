"""A real VS Code: code-server driven by headless Chromium, debugging examples/scene.cpp.

Each session stops at ``render``, selects frame ``main`` in the Call Stack view and reads,
from the page's DOM, what a user sees: the Variables view (every matrix's summary exactly as
the debugger's own ``print``/``frame variable`` shows it), a matrix expanded, a hover over a
matrix in the editor, Watch expressions and the ``matrix`` command in the Debug Console.

Sessions: GDB 18's DAP (the ``gdb-dap`` type the matrix-printers extension provides) and
lldb-vscode-16 (registered by the test-only adapters extension, as the LLDB DAP extension
would), each with only the extension loading the printers; and lldb-vscode-16 with the
loading line in launch.json, which the extension must leave as it is.  Screenshots of every
view go to the test's temporary directory; with $MATRIX_SCREENSHOTS set, the Variables view
collapsed and expanded under each adapter are copied there (the README's pictures).
"""

import json
import os
import re
import shutil
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
for _directory in ("gdb", "lldb"):
    sys.path.insert(0, os.path.join(os.path.dirname(HERE), _directory))

import gdb_harness  # noqa: E402
import lldb_harness  # noqa: E402
import vscode_harness  # noqa: E402
from vscode_harness import ROOT, support  # noqa: E402

MATRICES = ["raw", "sheared", "rig", "bone", "d3d_projection", "d3d_world", "corrupted"]
# glm::translate(1, 2, 3) * glm::rotate(30°, z) * glm::scale(2, 3, 4), as scene.cpp builds raw
RAW_PARTS = [("translation", "(1, 2, 3)"), ("rotation", "(0°, 0°, 30°)"),
             ("scale", "(2, 3, 4)")]
PART_NAMES = ["translation", "rotation", "scale", "quaternion", "row0", "row1", "row2", "row3"]
SCREENSHOTS = os.environ.get("MATRIX_SCREENSHOTS")

_missing = vscode_harness.missing_tools()
pytestmark = pytest.mark.skipif(bool(_missing), reason="VS Code test setup not installed (%s): "
                                "run %s" % (_missing, vscode_harness.SETUP_HINT))


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    build = tmp_path_factory.mktemp("scene")
    program = str(build / "scene")
    subprocess.run(["g++", "-g", "-O0", "-std=c++17", "-I/usr/include/eigen3", "-o", program,
                    os.path.join(ROOT, "examples", "scene.cpp")], check=True, timeout=300)
    return program


def _session(code_server, tmp_path, name, configuration, console):
    shots = str(tmp_path / "screenshots")
    os.makedirs(shots, exist_ok=True)
    folder = vscode_harness.workspace(tmp_path, configuration)
    result = vscode_harness.drive({
        "url": code_server.url(folder), "shots": shots, "name": name,
        "profile": str(tmp_path / "chromium-profile"), "expand": "raw", "hover": "raw",
        "watch": ["raw"] + (["$matrix_rotation(raw, 2)"] if name.startswith("gdb") else []),
        "console": console})
    assert "error" not in result, result.get("error")
    return result


def _keep_pictures(result, name):
    """The README's pictures, from a session whose views were all checked."""
    if not SCREENSHOTS:
        return
    os.makedirs(SCREENSHOTS, exist_ok=True)
    for view in ("variables", "expanded"):
        source = [path for path in result["screenshots"] if path.endswith("-%s.png" % view)]
        shutil.copyfile(source[0], os.path.join(SCREENSHOTS, "vscode-%s-%s.png" % (name, view)))


def _gdb_expected(gdb, program):
    lines, errors = gdb_harness.run(gdb, program, ["break render", "run", "up"] + [
        "print " + name for name in MATRICES + ["$matrix_rotation(raw, 2)"]])
    values = gdb_harness.history(lines)
    assert not gdb_harness.NO_TRACEBACK.search(errors), errors
    return {name: values[index + 1] for index, name in enumerate(MATRICES + ["rotation z"])}


def _lldb_expected(program):
    run = lldb_harness.run(program, ["frame variable " + name for name in MATRICES],
                           stop="render")
    return {name: lldb_harness.value_line(run.first("frame variable " + name))
            .split(" = ", 1)[1] for name in MATRICES}


def _locals(result):
    """{name: value} of main's locals, the rows one level below the Locals scope."""
    levels = [level for level, name, _ in result["variables"] if name == "raw"]
    assert levels, result["variables"]
    return {name: value for level, name, value in result["variables"] if level == levels[0]}


def _check_view(result, expected):
    shown = _locals(result)
    for name in MATRICES:
        assert shown[name] == expected[name], (name, shown)
        assert shown[name] == shown[name].strip(), name
    names = [name for name, _ in result["children"]]
    assert names == PART_NAMES, result["children"]
    assert [tuple(child) for child in result["children"][:3]] == RAW_PARTS
    for name, value in result["children"][3:]:
        numbers = value.strip("()").split(", ")
        assert len(numbers) == 4 and all(re.match(r"^-?[\d.e+-]+$", n) for n in numbers), name
    assert expected["raw"] in result["hover"], result["hover"]
    assert result["watch"][0] == ["raw", expected["raw"]]
    report = "\n".join(result["console"])
    assert "summary:     " + expected["raw"] in report, report
    assert "Traceback" not in report


def test_gdb_dap_shows_summaries_with_only_the_extension(code_server, scene, tmp_path):
    gdb = gdb_harness.gdb18()
    if not gdb:
        pytest.skip(gdb_harness.SKIP_REASONS["gdb18"])
    expected = _gdb_expected(gdb, scene)
    result = _session(code_server, tmp_path, "gdb-dap", {
        "name": "scene (GDB DAP)", "type": "gdb-dap", "request": "launch", "program": scene,
        "cwd": ROOT, "gdbPath": gdb}, "matrix raw")
    _check_view(result, expected)
    assert result["watch"][1] == ["$matrix_rotation(raw, 2)", expected["rotation z"]]
    # a std::vector of nodes: libstdc++'s value text (the extension adds its printers)
    assert _locals(result)["nodes"] == "std::vector of length 4, capacity 4"
    _keep_pictures(result, "gdb-dap")


@pytest.fixture
def lldb_vscode():
    path = shutil.which(lldb_harness.LLDB_VSCODE)
    if not path:
        pytest.skip("lldb-vscode-16 not found (apt-get install lldb-16)")
    return path


def test_lldb_dap_shows_summaries_with_only_the_extension(code_server, scene, tmp_path,
                                                         lldb_vscode):
    result = _session(code_server, tmp_path, "lldb-dap", {
        "name": "scene (lldb-dap)", "type": "lldb-dap", "request": "launch", "program": scene,
        "cwd": ROOT, "debugAdapterExecutable": lldb_vscode}, "`matrix raw")
    _check_view(result, _lldb_expected(scene))
    _keep_pictures(result, "lldb-dap")


def test_lldb_dap_with_the_loading_line_in_launch_json(code_server, scene, tmp_path,
                                                       lldb_vscode):
    # the extension sees the user's own line and adds none: imported once, as launch.json says
    result = _session(code_server, tmp_path, "lldb-dap-launch-json", {
        "name": "scene (lldb-dap, launch.json)", "type": "lldb-dap", "request": "launch",
        "program": scene, "cwd": ROOT, "debugAdapterExecutable": lldb_vscode,
        "initCommands": [lldb_harness.IMPORT]}, "`matrix raw")
    _check_view(result, _lldb_expected(scene))
