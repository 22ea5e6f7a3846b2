"""`matrix set children auto|on|off`: synthetic children in IDE adapters only, unless forced.

On the command line LLDB shows a matrix's summary alone, so the formatters
add no synthetic children there (auto): one Python call per element of a
printed container instead of two.  lldb-vscode (and CodeLLDB:
test_lldb_codelldb_view.py) keep the parts; ``on`` and ``off`` force
either way.  The calls are counted by wrapping the providers in the
debugger's own Python.
"""

import shutil

import pytest

import dap_client
import lldb_harness
from lldb_harness import support

WORLD = dict(support.expectations())["world"]
PARTS = ["translation", "rotation", "scale", "quaternion", "row0", "row1", "row2", "row3"]

_COUNT = """\
import lldb_formatters.providers as providers
calls = {"summary": 0, "children": 0}
_summary, _init = providers.matrix_summary, providers.MatrixChildren.__init__
def counted_summary(*arguments):
    calls["summary"] += 1
    return _summary(*arguments)
def counted_init(self, *arguments):
    calls["children"] += 1
    _init(self, *arguments)
providers.matrix_summary = counted_summary
providers.MatrixChildren.__init__ = counted_init
"""


def _counted(program, tmp_path, before, commands):
    script = tmp_path / "count.py"
    script.write_text(_COUNT, encoding="utf-8")
    run = lldb_harness.run(program, commands + ["script print('calls', calls)"], before=[
        "script exec(open(%r).read())" % str(script)] + before)
    run.assert_clean()
    counted = run.output("script print('calls', calls)")
    assert len(counted) == 1 and counted[0].startswith("calls "), counted
    return run, eval(counted[0][len("calls "):])  # a dict the script printed


def test_the_command_line_shows_no_children_and_calls_python_once_per_element(matrices,
                                                                              tmp_path):
    run, calls = _counted(matrices, tmp_path, [], ["frame variable many",
                                                   "frame variable -P 1 world_ptr"])
    lines = run.output("frame variable many")
    assert lines[1:] == ["  [0] = " + WORLD, "  [1] = " + dict(support.expectations())["mirror"],
                         "}"]
    assert calls == {"summary": 2 + 1, "children": 0}  # many's two, world_ptr's one
    # through a pointer LLDB 16 would go on with the referent's own members (glm's):
    # the summary alone, as GDB's `print *world_ptr` (issue 22)
    pointed = run.output("frame variable -P 1 world_ptr")
    assert len(pointed) == 1 and pointed[0].endswith(" " + WORLD), pointed
    raw = lldb_harness.run(matrices, ["frame variable --raw world", "v -R world"])
    raw.assert_clean()
    for command in ("frame variable --raw world", "v -R world"):
        assert "value = {" in raw.output(command)[1], command  # glm's own members


def test_children_on_gives_the_command_line_the_parts(matrices, tmp_path):
    run, calls = _counted(matrices, tmp_path, ["matrix set children on"],
                          ["frame variable many", "frame variable world.translation"])
    assert calls["summary"] == 2 and calls["children"] >= 2
    assert run.output("frame variable world.translation") == [
        "(float[3]) translation = (1, 2, 3) ([0] = 1, [1] = 2, [2] = 3)"]


def test_the_setting_switches_both_ways_and_rejects_other_values(matrices):
    count = "script print(lldb.frame.FindVariable('world').GetNumChildren())"
    run = lldb_harness.run(matrices, [
        "matrix show children", count, "matrix set children on", count,
        "matrix set children off", count, "matrix set children ON", "matrix show children"])
    run.assert_clean()
    assert run.output("matrix show children", 0) == ["children = auto"]
    assert [run.output(count, index) for index in range(3)] == [["1"], ["8"], ["1"]]
    assert run.output("matrix show children", 1) == ["children = on"]
    wrong = lldb_harness.run(matrices, ["matrix set children sometimes"])
    assert "error: children must be one of auto, on, off, got 'sometimes'" in wrong.stderr


def _dap_world(program, init_commands):
    """lldb-vscode's view of ``world``: (its value, the names of its children)."""
    client = dap_client.DapClient([lldb_harness.LLDB_VSCODE], cwd=lldb_harness.ROOT,
                                  env=lldb_harness.environment())
    try:
        variables = lldb_harness.dap_locals(client, program, [lldb_harness.IMPORT] + init_commands)
        world = variables["world"]
        children = client.request("variables", {
            "variablesReference": world["variablesReference"]})["variables"]
        return world["value"].strip(), [child["name"] for child in children]
    finally:
        client.close()


@pytest.mark.skipif(shutil.which(lldb_harness.LLDB_VSCODE) is None,
                    reason="lldb-vscode-16 not found (apt-get install lldb-16)")
def test_lldb_vscode_shows_the_parts_unless_children_is_off(matrices):
    assert _dap_world(matrices, []) == (WORLD, PARTS)
    assert _dap_world(matrices, ["matrix set children off"]) == (WORLD, ["value"])
