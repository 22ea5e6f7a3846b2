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
import sys

import pytest

import vscode_harness

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import scan_json  # noqa: E402  (tests/scan_json.py)

VIEW = os.path.join(vscode_harness.ROOT, "vscode", "transform_view.js")
TRIO = os.path.join(vscode_harness.ROOT, "schema", "examples", "scan-trio.jsonl")

_RUN = r"""
const Module = require('module');
const [file, consoleMode, trio, sampled] = process.argv.slice(1);
const vscode = { workspace: { getConfiguration: (section) => ({ get: (key, fallback) =>
    section === 'lldb' && key === 'consoleMode' && consoleMode ? consoleMode : fallback }) } };
const load = Module._load;
Module._load = function (request, ...rest) {
    return request === 'vscode' ? vscode : load.call(this, request, ...rest);
};
const view = require(file);
const line = (type) => view.commandLine({ type }, 'matrix m --json');
const fs = require('fs');
// typed arrays as JSON arrays
const plain = (scan) => Object.assign({}, scan, { positions: Array.from(scan.positions),
                                                  indices: Array.from(scan.indices) });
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
    trio: plain(view.compactScan(view.documentsIn(fs.readFileSync(trio, 'utf8')))),
    sampled: (() => {
        const scan = view.compactScan(view.documentsIn(sampled));
        return Object.assign(plain(scan), { note: view.sampledNote(scan) });
    })(),
    expressions: [view.expressionOf({ variable: { name: 'm', evaluateName: 'scene.m' } }),
                  view.expressionOf({ variable: { name: 'm' } }),
                  view.expressionOf('nodes[2].local'), view.expressionOf(undefined)],
})));
"""


# a sampled scan of 23 elements, one in every 5 (0, 5, 10, 15, 20) in two chunks: element 7
# mirrored (off the grid), 10 non-finite (on it), 12 unreadable; 3x3 translations would be null
SAMPLED = "\n".join(json.dumps(line) for line in [
    {"schema": "matrix-scan/2", "line": "header", "expression": "v", "description": "d",
     "total": 23, "step": 5, "engine": None, "notes": []},
    {"schema": "matrix-scan/2", "line": "chunk", "first": 0, "count": 12, "done": 12,
     "total": 23, "progress": 12 / 23, "step": 5,
     "translations": [0, 0, 0, 5, 0, 0, None, None, None], "scales": [1] * 6 + [None] * 3,
     "anomalies": [{"index": 7, "kind": "affine", "flags": ["mirrored"],
                    "translation": [7, 1, 0], "scale": [1, 1, -1]},
                   {"index": 10, "kind": "non-finite", "flags": [], "translation": None,
                    "scale": None}]},
    {"schema": "matrix-scan/2", "line": "chunk", "first": 12, "count": 11, "done": 23,
     "total": 23, "progress": 1.0, "step": 5, "translations": [15, 0, 0, 20, 0, 0],
     "scales": [1] * 6, "anomalies": [{"index": 12, "kind": "unreadable", "flags": [],
                                       "translation": None, "scale": None}]}]) + "\n"


def _run(console_mode=""):
    if not os.path.exists(vscode_harness.NODE):
        pytest.skip("node 24 not installed: run %s" % vscode_harness.SETUP_HINT)
    done = subprocess.run([vscode_harness.NODE, "-e", _RUN, VIEW, console_mode, TRIO, SAMPLED],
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
    elements = scan_json.json_elements(lines)
    placed = [e for e in elements if e["translation"] is not None]
    trio = _run()["trio"]
    assert sorted(trio["indices"]) == [e["index"] for e in placed]
    assert {trio["indices"][k]: trio["positions"][3 * k:3 * k + 3]
            for k in range(len(trio["indices"]))} == {e["index"]: e["translation"]
                                                        for e in placed}
    # every element with a flag or a kind other than affine is an anomaly
    assert [trio["indices"][at] for at in trio["anomalies"]] == [
        e["index"] for e in placed if e["kind"] != "affine" or e["flags"]]
    assert trio["unplaced"] == [e["index"] for e in elements if e["translation"] is None]
    assert trio["header"]["total"] == len(elements) and trio["summary"]["complete"]
    assert trio["step"] == 1


def test_a_sampled_scan_draws_every_kth_element_and_every_anomaly():
    sampled = _run()["sampled"]
    points = {sampled["indices"][k]: sampled["positions"][3 * k:3 * k + 3]
              for k in range(len(sampled["indices"]))}
    assert points == {0: [0, 0, 0], 5: [5, 0, 0], 7: [7, 1, 0], 15: [15, 0, 0],
                      20: [20, 0, 0]}
    assert [sampled["indices"][at] for at in sampled["anomalies"]] == [7]
    assert sorted(sampled["unplaced"]) == [10, 12]
    assert sampled["note"] == ("a sample of 23 elements: one in every 5 (4 points) and every "
                               "anomaly (3); the counts are of all 23")


def test_the_expression_of_a_context_menu_row():
    out = _run()
    assert out["expressions"] == ["scene.m", "m", "nodes[2].local", None]


def test_a_failed_command_is_one_line():
    out = _run()
    no_printers, not_valid, slow, no_symbol = out["answers"]
    assert no_printers == {"line": out["noPrinters"]} and not_valid == {"line": out["noPrinters"]}
    assert slow["line"].startswith("the debugger's answer to \"matrix m --json\" timed out")
    assert no_symbol == {"line": 'No symbol "m" in current context.'}
