"""The Transform view's extension-host side without a VS Code (node, a stand-in ``vscode``):
the command line each adapter gets, the JSON read out of a command's output, a scan's JSON
Lines (the schema's own example, schema/examples/scan-trio.jsonl) turned into the arrays the
view draws, the expression a Variables or Watch context menu hands over, and the one line a
failed command becomes (no printers, a timeout, the debugger's error).  The real VS Code
test (test_view.py) shows all of it in the browser.
"""

import json
import os
import subprocess

import pytest

import vscode_harness

VIEW = os.path.join(vscode_harness.ROOT, "vscode", "transform_view.js")
TRIO = os.path.join(vscode_harness.ROOT, "schema", "examples", "scan-trio.jsonl")

_RUN = r"""
const Module = require('module');
const [file, consoleMode, trio] = process.argv.slice(1);
const vscode = { workspace: { getConfiguration: (section) => ({ get: (key, fallback) =>
    section === 'lldb' && key === 'consoleMode' && consoleMode ? consoleMode : fallback }) } };
const load = Module._load;
Module._load = function (request, ...rest) {
    return request === 'vscode' ? vscode : load.call(this, request, ...rest);
};
const view = require(file);
const line = (type) => view.commandLine({ type }, 'matrix m --json');
const fs = require('fs');
const answering = (reply) => ({ type: 'gdb-dap', customRequest: () => reply });
Promise.all([
    view.runCommand(answering(Promise.resolve({ result: 'Undefined command: "matrix".  Try "help".' })),
                    1, 'matrix m --json', 1000),
    view.runCommand(answering(Promise.reject(new Error("error: 'matrix' is not a valid command."))),
                    1, 'matrix m --json', 1000),
    view.runCommand(answering(new Promise(() => {})), 1, 'matrix m --json', 50),
    view.runCommand(answering(Promise.reject(new Error('No symbol "m" in current context.'))),
                    1, 'matrix m --json', 1000),
]).then((answers) => console.log(JSON.stringify({
    answers, noPrinters: view.NO_PRINTERS,
    lines: Object.fromEntries(['gdb-dap', 'cppdbg', 'lldb-dap', 'lldb-vscode', 'lldb', 'other']
        .map((type) => [type, line(type)])),
    one: view.documentsIn('note before\n{"a": [1,\n 2]}\n'),
    jsonLines: view.documentsIn('{"a": 1}\n{"b": 2}\n'),
    none: view.documentsIn('error: no such variable'),
    trio: view.compactScan(view.documentsIn(fs.readFileSync(trio, 'utf8'))),
    expressions: [view.expressionOf({ variable: { name: 'm', evaluateName: 'scene.m' } }),
                  view.expressionOf({ variable: { name: 'm' } }),
                  view.expressionOf('nodes[2].local'), view.expressionOf(undefined)],
    lengths: [view.lengthOf({ value: 'std::vector of length 1000000, capacity 1000000' }),
              view.lengthOf({ value: 'size=12' }), view.lengthOf({ indexedVariables: 7 }),
              view.lengthOf({ value: 'T=(1, 2, 3)' }), view.lengthOf(undefined)],
})));
"""


def _run(console_mode=""):
    if not os.path.exists(vscode_harness.NODE):
        pytest.skip("node 24 not installed: run %s" % vscode_harness.SETUP_HINT)
    done = subprocess.run([vscode_harness.NODE, "-e", _RUN, VIEW, console_mode, TRIO],
                          capture_output=True, text=True, timeout=60, check=True)
    return json.loads(done.stdout)


def test_each_adapter_gets_its_command_prefix():
    assert _run()["lines"] == {"gdb-dap": "matrix m --json", "cppdbg": "-exec matrix m --json",
                               "lldb-dap": "`matrix m --json",
                               "lldb-vscode": "`matrix m --json",
                               "lldb": "matrix m --json", "other": "matrix m --json"}
    assert _run("evaluate")["lines"]["lldb"] == "/cmd matrix m --json"


def test_documents_are_read_out_of_the_commands_output():
    out = _run()
    assert out["one"] == [{"a": [1, 2]}]
    assert out["jsonLines"] == [{"a": 1}, {"b": 2}]
    assert out["none"] is None


def test_a_scan_becomes_points_and_anomalies():
    with open(TRIO, encoding="utf-8") as handle:
        lines = [json.loads(line) for line in handle if line.strip()]
    elements = [e for line in lines if line["line"] == "chunk" for e in line["elements"]]
    placed = [e for e in elements if e["translation"] is not None]
    trio = _run()["trio"]
    assert trio["indices"] == [e["index"] for e in placed]
    assert trio["positions"] == [v for e in placed for v in e["translation"]]
    # every element with a flag or a kind other than affine is an anomaly
    assert [trio["indices"][at] for at in trio["anomalies"]] == [
        e["index"] for e in placed if e["kind"] != "affine" or e["flags"]]
    assert trio["unplaced"] == [e["index"] for e in elements if e["translation"] is None]
    assert trio["header"]["total"] == len(elements) and trio["summary"]["complete"]


def test_the_expression_and_length_of_a_context_menu_row():
    out = _run()
    assert out["expressions"] == ["scene.m", "m", "nodes[2].local", None]
    assert out["lengths"] == [1000000, 12, 7, None, None]


def test_a_failed_command_is_one_line():
    out = _run()
    no_printers, not_valid, slow, no_symbol = out["answers"]
    assert no_printers == {"line": out["noPrinters"]} and not_valid == {"line": out["noPrinters"]}
    assert slow["line"].startswith("the debugger's answer to \"matrix m --json\" timed out")
    assert no_symbol == {"line": 'No symbol "m" in current context.'}
