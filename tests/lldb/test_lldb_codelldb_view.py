"""What CodeLLDB shows, through the SB API it is built on.

CodeLLDB bundles its own LLDB (21-22) and cannot be installed here; it reads
a variable's text the same way for every LLDB: the summary, else the value,
else a summary of the first children.  This test loads the formatters the
way its ``initCommands`` do, into Debian's LLDB 16 driven from a standalone
Python (``PYTHONPATH=$(lldb-16 -P)``), and reads locals and their children
through the same SB calls.  The Python runs from a copy named ``codelldb``,
CodeLLDB's adapter's name: the formatters give matrices children in an IDE
adapter's process only (``matrix set children auto``).
"""

import json
import os
import shutil
import subprocess

import pytest

import lldb_harness
from lldb_harness import support

# the Python liblldb-16 was built for; an LLDB from a wheel (MATRIX_LLDB) has its own beside it
SYSTEM_PYTHON = (os.path.join(os.path.dirname(lldb_harness.LLDB), "python3")
                 if lldb_harness.debugserver() else "/usr/bin/python3")
DEBUGSERVER = lldb_harness.debugserver() or "/usr/lib/llvm-16/bin/lldb-server"

_VIEW = r"""
import json, sys
import lldb

def shown(value):
    # CodeLLDB: the summary, else the value, else a summary of the children
    text = value.GetSummary() or value.GetValue()
    if text:
        return text
    if value.MightHaveChildren():
        parts = []
        for index in range(min(value.GetNumChildren(), 4)):
            child = value.GetChildAtIndex(index)
            parts.append("%s:%s" % (child.GetName(), shown(child)))
        return "{" + ", ".join(parts) + "}"
    return ""

program, import_command, register_command = sys.argv[1:4]
debugger = lldb.SBDebugger.Create(False)
debugger.SetAsync(False)
interpreter = debugger.GetCommandInterpreter()
errors = []
for command in (import_command, register_command):
    result = lldb.SBCommandReturnObject()
    interpreter.HandleCommand(command, result)
    if not result.Succeeded():
        errors.append(result.GetError())
target = debugger.CreateTarget(program)
target.BreakpointCreateByName("stop_here")
process = target.LaunchSimple(None, None, None)
frame = process.GetSelectedThread().GetFrameAtIndex(1)
view = {}
for variable in frame.GetVariables(True, True, False, True):
    children = [(child.GetName(), shown(child), child.GetNumChildren())
                for child in (variable.GetChildAtIndex(i)
                              for i in range(variable.GetNumChildren()))]
    view[variable.GetName()] = {"shown": shown(variable), "children": children}
process.Kill()
print(json.dumps({"errors": errors, "view": view}))
"""


def _view(matrices, python):
    if not os.access(SYSTEM_PYTHON, os.X_OK) or not shutil.which(lldb_harness.LLDB):
        pytest.skip("needs %s and lldb-16" % SYSTEM_PYTHON)
    env = lldb_harness.environment({"LLDB_DEBUGSERVER_PATH": DEBUGSERVER})
    if not lldb_harness.debugserver():
        env["PYTHONPATH"] = subprocess.run([lldb_harness.LLDB, "-P"], capture_output=True,
                                           text=True).stdout.strip()
    else:  # a wheel's lldb is in its virtualenv, which a copy of its Python does not see
        env["PYTHONPATH"] = subprocess.run(
            [SYSTEM_PYTHON, "-c", "import site; print(site.getsitepackages()[0])"],
            capture_output=True, text=True).stdout.strip()
    completed = subprocess.run(
        [python, "-c", _VIEW, matrices, lldb_harness.IMPORT,
         "matrix register " + lldb_harness.USER_TYPE],
        capture_output=True, text=True, env=env, timeout=180, cwd=lldb_harness.ROOT)
    # lldb is there: its Python module missing is a failure, not a skip
    assert "No module named 'lldb'" not in completed.stderr, \
        "import lldb needs liblldb-16-dev: " + completed.stderr.strip()
    assert completed.returncode == 0, completed.stderr
    assert "Traceback" not in completed.stderr, completed.stderr
    result = json.loads(completed.stdout.strip().splitlines()[-1])
    assert result["errors"] == []
    return result["view"]


@pytest.fixture(scope="module")
def view(matrices, tmp_path_factory):
    """The view from a process named as CodeLLDB's adapter is."""
    codelldb = str(tmp_path_factory.mktemp("adapter") / "codelldb")
    if os.access(SYSTEM_PYTHON, os.X_OK):
        shutil.copy(SYSTEM_PYTHON, codelldb)  # a copy: /proc/self/exe names it, a link would not
    return _view(matrices, codelldb)


def test_outside_an_ide_adapter_a_matrix_keeps_its_summary_and_gets_no_parts(matrices):
    plain = _view(matrices, SYSTEM_PYTHON)
    assert plain["world"]["shown"] == dict(support.expectations())["world"]
    assert [name for name, _, _ in plain["world"]["children"]] == ["value"]  # glm's own member


def test_codelldb_shows_every_summary(view):
    for name, expected in support.expectations():
        assert view[name]["shown"] == expected, name


def test_codelldb_expands_a_matrix_into_its_parts(view):
    children = view["world"]["children"]
    assert [name for name, _, _ in children] == ["translation", "rotation", "scale",
                                                 "quaternion", "row0", "row1", "row2", "row3"]
    # the texts GDB's children show
    assert children[:3] == [["translation", "(1, 2, 3)", 3], ["rotation", "(0°, 0°, 30°)", 3],
                            ["scale", "(2, 3, 4)", 3]]


def test_codelldb_leaves_other_values_alone(view):
    assert view["plain"]["shown"] == "{a:7, b:2.5}"
    assert view["not_a_matrix"]["shown"] == "{[0]:1, [1]:2, [2]:3, [3]:4}"
    assert len(view["not_a_matrix"]["children"]) == 16
