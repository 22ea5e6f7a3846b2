"""The matrix-printers extension's configuration providers, run by node with a stand-in ``vscode``.

What each debug type's configuration becomes: the loading line added once, the user's own
lines kept, nothing added when the configuration already loads the printers or the setting
``matrixPrinters.enabled`` is off.  The real VS Code test (test_vscode.py) shows the result
in the views.
"""

import json
import os
import shutil
import subprocess
import sys

import pytest

import vscode_harness

HERE = os.path.dirname(os.path.abspath(__file__))
EXTENSION = os.path.join(vscode_harness.ROOT, "vscode", "extension.js")
BUNDLED = "/ext/bundled"

# A stand-in for the `vscode` module: records the registered providers, answers the setting.
_RUN = r"""
const Module = require('module');
const [extension, enabled, configs] = [process.argv[1], process.argv[2] === 'true',
                                       JSON.parse(process.argv[3])];
const providers = {}, factories = {}, trackers = {};
const vscode = {
    workspace: { getConfiguration: () => ({ get: (key, fallback) =>
        key === 'enabled' ? enabled : fallback }) },
    debug: {
        registerDebugConfigurationProvider: (type, p) => { providers[type] = p; return {}; },
        registerDebugAdapterDescriptorFactory: (type, f) => { factories[type] = f; return {}; },
        registerDebugAdapterTrackerFactory: (type, f) => { trackers[type] = f; return {}; },
        onDidChangeActiveStackItem: () => ({}),
        onDidTerminateDebugSession: () => ({}),
    },
    commands: { registerCommand: () => ({}) },
    DebugAdapterExecutable: class { constructor(command, args) {
        this.command = command; this.args = args; } },
};
const load = Module._load;
Module._load = function (request, ...rest) {
    return request === 'vscode' ? vscode : load.call(this, request, ...rest);
};
const mod = require(extension);
mod.activate({ extensionPath: '/ext', subscriptions: [] });
const out = configs.map((config) => providers[config.type]
    ? providers[config.type].resolveDebugConfiguration(undefined, config) : 'no provider');
const gdb = factories['gdb-dap'].createDebugAdapterDescriptor(
    { configuration: { gdbPath: '/opt/gdb18/bin/gdb' } });
const message = { type: 'response', command: 'variables', body: { variables: [
    { value: ' T=(1, 2, 3)' }, { value: '  two' }, { value: '7' }] } };
const tracker = trackers['lldb-dap'].createDebugAdapterTracker();
if (tracker) tracker.onDidSendMessage(message);
console.log(JSON.stringify({ configs: out, gdb: { command: gdb.command, args: gdb.args },
                             values: message.body.variables.map((v) => v.value),
                             types: Object.keys(providers).sort() }));
"""

GDB_LINE = "source %s/gdb_printers/load.py" % BUNDLED
LLDB_LINE = "command script import %s/lldb_formatters" % BUNDLED


def _resolve(configs, enabled=True):
    node = vscode_harness.NODE if os.path.exists(vscode_harness.NODE) else shutil.which("node")
    if not node:
        pytest.skip("node not found: run " + vscode_harness.SETUP_HINT)
    completed = subprocess.run([node, "-e", _RUN, EXTENSION, "true" if enabled else "false",
                                json.dumps(configs)], capture_output=True, text=True,
                               timeout=60, check=True)
    return json.loads(completed.stdout)


def test_each_debug_type_gets_its_loading_line_once():
    result = _resolve([
        {"type": "cppdbg", "request": "launch", "program": "a.out"},
        {"type": "lldb-dap", "request": "launch", "program": "a.out"},
        {"type": "lldb-vscode", "request": "launch", "program": "a.out"},
        {"type": "lldb", "request": "launch", "program": "a.out"}])
    assert result["types"] == ["cppdbg", "lldb", "lldb-dap", "lldb-vscode"]
    cppdbg, *lldbs = result["configs"]
    assert [entry["text"] for entry in cppdbg["setupCommands"]] == ["-enable-pretty-printing",
                                                                    GDB_LINE]
    for config in lldbs:
        assert config["initCommands"] == [LLDB_LINE]
        assert config["program"] == "a.out"


def test_the_users_own_lines_are_kept_and_never_doubled():
    own_gdb = [{"text": "-enable-pretty-printing"}, {"text": "set print pretty on"}]
    own_lldb = ["settings set target.x86-disassembly-flavor intel"]
    result = _resolve([
        {"type": "cppdbg", "setupCommands": own_gdb},
        {"type": "lldb-dap", "initCommands": own_lldb},
        {"type": "cppdbg", "setupCommands": [{"text": "source /home/me/mp/gdb_printers/load.py"}]},
        {"type": "lldb", "initCommands": ["command script import /home/me/mp/lldb_formatters"]},
        {"type": "lldb-dap", "preRunCommands": ["command script import ~/mp/lldb_formatters"]}])
    gdb, lldb, gdb_loaded, lldb_loaded, lldb_prerun = result["configs"]
    assert gdb["setupCommands"] == own_gdb + [
        {"description": "matrix-printers", "text": GDB_LINE, "ignoreFailures": True}]
    assert lldb["initCommands"] == own_lldb + [LLDB_LINE]
    assert gdb_loaded["setupCommands"] == [{"text": "source /home/me/mp/gdb_printers/load.py"}]
    assert lldb_loaded["initCommands"] == ["command script import /home/me/mp/lldb_formatters"]
    assert "initCommands" not in lldb_prerun
    # resolving a resolved configuration again adds nothing
    again = _resolve([gdb, lldb])["configs"]
    assert again == [gdb, lldb]


def test_gdb_dap_loads_the_printers_and_libstdcxx_on_the_command_line():
    gdb = _resolve([])["gdb"]
    assert gdb["command"] == "/opt/gdb18/bin/gdb"
    assert gdb["args"][:2] == ["-i", "dap"]
    assert ["-iex", GDB_LINE] == gdb["args"][-2:]
    assert "add-auto-load-scripts-directory /usr/share/gdb/auto-load" in gdb["args"]


def test_lldb_vscode_16s_leading_space_is_dropped_and_nothing_else():
    assert _resolve([])["values"] == ["T=(1, 2, 3)", "  two", "7"]


def test_the_setting_turns_everything_off():
    configs = [{"type": "cppdbg"}, {"type": "lldb-dap"}, {"type": "lldb"}]
    result = _resolve(configs, enabled=False)
    assert result["configs"] == configs
    assert not any("load.py" in word for word in result["gdb"]["args"])
    assert result["values"] == [" T=(1, 2, 3)", "  two", "7"]


def test_matrix_printers_vscode_points_at_the_extension():
    completed = subprocess.run([sys.executable, "-m", "matrix_install", "vscode"],
                               capture_output=True, text=True, cwd=vscode_harness.ROOT,
                               timeout=60, check=True)
    assert json.loads(completed.stdout)["configurations"]  # the JSON alone on stdout
    assert "VS Code extension" in completed.stderr
    assert "build-vscode-extension.sh" in completed.stderr
