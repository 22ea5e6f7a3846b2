"""Benchmark of the Transform view's data path (issue 20 item 6), stage by stage, without a VS
Code: the DAP requests the extension sends, to the debug adapters it talks to.

    python3 bench/bench_view.py [--repeat R] [--adapter gdb-dap|lldb-dap]

On tests/vscode/view_scene.cpp stopped in `render` (GDB 18's `gdb -i dap` and lldb-vscode-16),
medians of R (default 5) runs:

1. the debugger alone: `matrix scan crowd --sample 200000 --json` (100 000 glm::mat4) timed
   inside the debugger's Python around the command, its output captured;
2. the DAP `evaluate` request the view sends (`repl` context), from request to response: the
   command and the transport of its output;
3. the extension host: the view's own code (vscode/transform_view.js: documentsIn,
   compactScan) reading the response node gets, and JSON.parse of the DAP message around it;
4. one matrix: `evaluate` of `matrix raw --json`;
5. what the Variables view asks at a stop: `scopes` and `variables` of main's frame.

Goals (issue 20): one matrix within 200 ms of a stop, 100 000 elements within 2 s; the ratios
to the Variables view's own requests are printed beside.  The webview's own stages (passing
the arrays to the page, drawing them) are measured by tests/vscode/test_view.py in the real
VS Code, which prints every stage of each update.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [os.path.join(ROOT, "tests"), os.path.join(ROOT, "tests", "gdb"),
                os.path.join(ROOT, "tests", "lldb"), os.path.join(ROOT, "tests", "vscode")]

import dap_client  # noqa: E402
import gdb_harness  # noqa: E402
import lldb_harness  # noqa: E402
import scan_fixture  # noqa: E402
import vscode_harness  # noqa: E402

SCAN = "matrix scan crowd --sample 200000 --json"
ONE = "matrix raw --json"
# inside each debugger's Python: the command alone, its output captured (seconds, bytes)
TIMED = {
    "gdb-dap": "python import time as _t; _s = _t.perf_counter(); _o = gdb.execute(%r, "
               "to_string=True); print(_t.perf_counter() - _s, len(_o))",
    "lldb-dap": "script import time as _t; _r = lldb.SBCommandReturnObject(); "
                "_s = _t.perf_counter(); lldb.debugger.GetCommandInterpreter()"
                ".HandleCommand(%r, _r); print(_t.perf_counter() - _s, len(_r.GetOutput()))",
}
PREFIX = {"gdb-dap": "", "lldb-dap": "`"}

# the view's own reading of a response (vscode/transform_view.js), in node
READ = r"""
const Module = require('module');
const vscode = { workspace: { getConfiguration: () => ({ get: (key, fallback) => fallback }) } };
const load = Module._load;
Module._load = function (request, ...rest) {
    return request === 'vscode' ? vscode : load.call(this, request, ...rest);
};
const view = require(process.argv[1]);
const wire = require('fs').readFileSync(process.argv[2], 'utf8');
const times = [];
for (let run = 0; run < Number(process.argv[3]); ++run) {
    const started = performance.now();
    const result = JSON.parse(wire).body.result;
    const parsed = performance.now();
    const scan = view.compactScan(view.documentsIn(result));
    times.push({ dap: parsed - started, view: performance.now() - parsed,
                 points: scan.indices.length });
}
console.log(JSON.stringify(times));
"""


def _program(out):
    path = os.path.join(out, "view_scene")
    subprocess.run(["g++", "-g", "-O0", "-std=c++17", "-I/usr/include/eigen3", "-o", path,
                    os.path.join(ROOT, "tests", "vscode", "view_scene.cpp")], check=True,
                   timeout=600)
    return path


def _client(adapter, program):
    if adapter == "gdb-dap":
        command = [gdb_harness.gdb18(), "-i", "dap", "-nx", "-iex", "set debuginfod enabled off"]
        for line in list(gdb_harness.SYSTEM_PRINTERS) + ["source " + gdb_harness.LOAD]:
            command += ["-iex", line]
        return dap_client.DapClient(command, env=gdb_harness.environment()), {}
    # the system's Python for LLDB 16 (pyenv's first on PATH has no numpy)
    client = dap_client.DapClient([lldb_harness.LLDB_VSCODE],
                                  env=lldb_harness.environment(scan_fixture.SYSTEM))
    return client, {"initCommands": [lldb_harness.IMPORT]}


def _stopped(adapter, program):
    """(client, main's frame id) stopped in render."""
    client, extra = _client(adapter, program)
    client.request("initialize", {"clientID": "vscode", "adapterID": adapter,
                                  "linesStartAt1": True, "columnsStartAt1": True,
                                  "pathFormat": "path"})
    launch = client.send("launch", dict(extra, program=program, cwd=ROOT))
    client.event("initialized")
    client.request("setFunctionBreakpoints", {"breakpoints": [{"name": "render"}]})
    client.request("configurationDone")
    client.response(launch, timeout=120)
    stopped = client.event("stopped", timeout=300)
    thread = stopped.get("threadId") or client.request("threads")["threads"][0]["id"]
    frames = client.request("stackTrace", {"threadId": thread})["stackFrames"]
    return client, next(frame["id"] for frame in frames if frame["name"].startswith("main"))


def _timed(run):
    started = time.perf_counter()
    value = run()
    return time.perf_counter() - started, value


def _evaluate(client, adapter, frame, text):
    return client.request("evaluate", {"expression": PREFIX[adapter] + text, "context": "repl",
                                       "frameId": frame}, timeout=600).get("result", "")


def _variables(client, frame):
    scopes = client.request("scopes", {"frameId": frame})["scopes"]
    for scope in scopes:
        if not scope.get("expensive"):
            client.request("variables", {"variablesReference": scope["variablesReference"]})


def _node_stages(result, repeat):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as wire:
        json.dump({"seq": 1, "type": "response", "body": {"result": result}}, wire)
    try:
        out = subprocess.run([vscode_harness.NODE, "-e", READ,
                              os.path.join(ROOT, "vscode", "transform_view.js"), wire.name,
                              str(repeat + 1)], capture_output=True, text=True, check=True,
                             timeout=600).stdout
    finally:
        os.unlink(wire.name)
    return json.loads(out)[1:]  # the first run warms node's JIT


def measure(adapter, program, repeat):
    client, frame = _stopped(adapter, program)
    try:
        _evaluate(client, adapter, frame, "matrix scan crowd --count 10 --json")  # numpy's import
        runs = {"debugger": [], "evaluate": [], "one": [], "variables": []}
        result = ""
        for _ in range(repeat):
            inside = _evaluate(client, adapter, frame, TIMED[adapter] % SCAN).split()
            runs["debugger"].append(float(inside[-2]))
            seconds, result = _timed(lambda: _evaluate(client, adapter, frame, SCAN))
            runs["evaluate"].append(seconds)
            runs["one"].append(_timed(lambda: _evaluate(client, adapter, frame, ONE))[0])
            runs["variables"].append(_timed(lambda: _variables(client, frame))[0])
    finally:
        client.close()
    node = _node_stages(result, repeat)
    median = {name: statistics.median(values) * 1000 for name, values in runs.items()}
    median["dap parse"] = statistics.median(run["dap"] for run in node)
    median["view parse"] = statistics.median(run["view"] for run in node)
    median["points"] = node[0]["points"]
    median["bytes"] = len(result)
    return median


def report(adapter, m):
    total = m["evaluate"] + m["dap parse"] + m["view parse"]
    print("%s, 100 000 glm::mat4 (%d points, %.1f MB):" % (adapter, m["points"], m["bytes"] / 1e6))
    print("  the debugger's command alone  %6.0f ms" % m["debugger"])
    print("  evaluate, request to response %6.0f ms (transport %.0f ms)"
          % (m["evaluate"], m["evaluate"] - m["debugger"]))
    print("  the extension host: the DAP message %.0f ms, the view's reading %.0f ms"
          % (m["dap parse"], m["view parse"]))
    print("  to the webview's message      %6.0f ms (goal 2000; ratio to the Variables "
          "view's requests %.0f)" % (total, total / m["variables"]))
    print("  one matrix: evaluate          %6.1f ms (goal 200; ratio to the Variables view's "
          "requests %.2f)" % (m["one"], m["one"] / m["variables"]))
    print("  the Variables view's requests %6.1f ms (scopes and variables of main)"
          % m["variables"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--adapter", choices=("gdb-dap", "lldb-dap"), action="append")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as out:
        program = _program(out)
        for adapter in args.adapter or ("gdb-dap", "lldb-dap"):
            report(adapter, measure(adapter, program, args.repeat))


if __name__ == "__main__":
    main()
