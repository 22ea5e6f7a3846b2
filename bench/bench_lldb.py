"""Benchmarks of the LLDB formatters (issue 13, item 7): ratios measured side by side in one run.

    python3 bench/bench_lldb.py [--repeat N] [--lldb lldb-16]

1. `frame variable matrices`, a std::vector<glm::mat4> of 10 000, with
   `settings set target.max-children-count 100000`: the whole LLDB process
   with the formatters loaded vs without them (goal: <= 0.2; LLDB's own
   form of glm is slow).  "The command alone" runs from inside `script`,
   already in LLDB's Python session, so it leaves out the per-call entry
   into that session that the whole process pays.  On the command line the
   formatters add no synthetic children (`matrix set children auto`: only
   in lldb-dap/lldb-vscode/CodeLLDB), one Python call per element;
   "children on" is the command line with them.
2. The cost on values that are no matrix: `frame variable plain_array`,
   10 000 plain structs, loaded vs not (goal: <= 1.05), timed inside LLDB
   around the command alone and as the whole process.

For scale, (1) has floors, timed as the whole process, each also given as
microseconds per element beyond the first: a string summary (`-s`, no
Python at all); a Python summary that returns a constant (what entering
LLDB's Python session costs per call: LLDB 16 and 23 compile and run a
line of Python through `code.InteractiveConsole` to set lldb.frame and
friends, and ask `inspect.signature` of the function, on every call); the
same with the signature stored as ``__signature__`` (as the formatters
do); a minimal one-read summary, without and with the stored signature;
and the minimal beside a synthetic provider that does nothing (LLDB
creates a provider for every element it prints, used or not).

The floor of issue 21.8 is the minimal one-read summary that returns a
constant ("read, constant": it reads the 64 bytes, as any summary of the
matrix must; goal: the formatters <= 1.08x it, the whole process), given
also with its signature stored.

3. lldb-dap (lldb-vscode-16): expanding the first 100 elements of the
   std::vector<glm::mat4> -- the ``variables`` request VS Code sends, timed
   from request to response and as the adapter's CPU time (its threads'
   schedstat), with the formatters vs without them (goal: <= 2).  Each
   element shown costs LLDB a Python call per entry point it asks of a
   summary or a synthetic provider, each entering LLDB's Python session
   (see above); the counts per element are printed beside.

Runs alternate between the variants so drift on a shared machine hits all
of them; the figures are medians of wall-clock seconds, and of CPU seconds
(LLDB's, lldb-server's and the program's) for the whole process.
"""

import argparse
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests"))
sys.path.insert(0, os.path.join(ROOT, "tests", "lldb"))

import dap_client  # noqa: E402
import lldb_harness  # noqa: E402
import support  # noqa: E402

TIMED = ("script import time; _result = lldb.SBCommandReturnObject(); "
         "_start = time.perf_counter(); "
         "lldb.debugger.GetCommandInterpreter().HandleCommand('frame variable %s', _result); "
         "print('command-seconds %%.4f %%d' %% (time.perf_counter() - _start, "
         "len(_result.GetOutput())))")

MINIMAL = '''\
import inspect
import struct

import lldb


def summary(valobj, internal_dict):
    error = lldb.SBError()
    raw = valobj.GetNonSyntheticValue().GetData().ReadRawData(error, 0, 64)
    numbers = struct.unpack("=16f", raw)
    return "T=(%g, %g, %g)" % numbers[12:15]


def constant(valobj, internal_dict):
    return "T=(1, 2, 3)"


def read_constant(valobj, internal_dict):
    error = lldb.SBError()
    raw = valobj.GetNonSyntheticValue().GetData().ReadRawData(error, 0, 64)
    return "T=(1, 2, 3)" if raw is not None and len(raw) == 64 else "?"


class NoChildren:
    def __init__(self, valobj, internal_dict):
        self.valobj = valobj

    def num_children(self):
        return 0


def __lldb_init_module(debugger, internal_dict):
    function = {"constant": "constant", "read": "read_constant"}.get("@VARIANT@".split(",")[0],
                                                                     "summary")
    if "@VARIANT@".endswith("kept"):
        globals()[function].__signature__ = inspect.signature(globals()[function])
    debugger.HandleCommand('type summary add -w minimal -x "^glm::mat<.+>$" -F '
                           'minimal_summary.' + function)
    if "@VARIANT@" == "with synthetic":
        debugger.HandleCommand('type synthetic add -w minimal -x "^glm::mat<.+>$" -l '
                               'minimal_summary.NoChildren')
    debugger.HandleCommand("type category enable minimal")
'''

FLOORS = ("constant", "constant, kept", "alone", "alone, kept", "with synthetic", "read, constant",
          "read, constant, kept")

# the same line from a string summary: what LLDB itself spends, with no Python call
STRING_SUMMARY = ['type summary add -w minimal -x "^glm::mat<.+>$" -s "T=(1, 2, 3)"',
                  "type category enable minimal"]


def whole_process(lldb, program, expression, load_commands):
    """(Seconds, CPU seconds) of the whole LLDB process that prints ``frame variable EXPRESSION``.

    The CPU seconds are LLDB's, lldb-server's and the program's, user and system.
    """
    arguments = _arguments(lldb, program, load_commands, "frame variable " + expression)
    start, cpu = time.perf_counter(), _children_cpu()
    finished = subprocess.run(arguments, capture_output=True, text=True,
                              env=lldb_harness.environment())
    seconds, cpu = time.perf_counter() - start, _children_cpu() - cpu
    if finished.stderr or "frame variable " + expression not in finished.stdout:
        raise SystemExit("lldb failed:\n" + finished.stdout[-2000:] + finished.stderr[-2000:])
    return seconds, cpu


def _children_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def command_alone(lldb, program, expression, load_commands):
    """Seconds for the ``frame variable EXPRESSION`` command alone, timed inside LLDB."""
    arguments = _arguments(lldb, program, load_commands, TIMED % expression)
    finished = subprocess.run(arguments, capture_output=True, text=True,
                              env=lldb_harness.environment())
    timed = [line for line in finished.stdout.splitlines() if line.startswith("command-seconds")]
    if not timed or finished.stderr:
        raise SystemExit("lldb failed:\n" + finished.stdout[-2000:] + finished.stderr[-2000:])
    return float(timed[0].split()[1])


def _arguments(lldb, program, load_commands, command):
    arguments = [lldb, "--no-lldbinit", "-b"]
    for each in load_commands:
        arguments += ["-o", each]
    return arguments + ["-o", "settings set target.max-children-count 100000",
                        "-o", "breakpoint set -n stop_here", "-o", "run", "-o", "up",
                        "-o", command, program]


def compare(lldb, program, expression, variants, repeat, whole_only=()):
    """{variant: (median whole-process s, median command s, best whole, best command,
    median whole-process CPU s)}.

    The runs of the variants are interleaved; those in ``whole_only`` are timed
    as the whole process only (their command figures are NaN).
    """
    timings = {name: ([], [], []) for name in variants}
    for _ in range(repeat):
        for name, load_commands in variants.items():
            seconds, cpu = whole_process(lldb, program, expression, load_commands)
            timings[name][0].append(seconds)
            timings[name][2].append(cpu)
            if name not in whole_only:
                timings[name][1].append(command_alone(lldb, program, expression, load_commands))
    nan = float("nan")
    return {name: (statistics.median(whole), statistics.median(alone) if alone else nan,
                   min(whole), min(alone) if alone else nan, statistics.median(cpu))
            for name, (whole, alone, cpu) in timings.items()}


def whole(figures):
    """(median, best, median CPU) of the whole-process runs."""
    return figures[0], figures[2], figures[4]


def alone(figures):
    """(median, best) of the command-alone runs."""
    return figures[1], figures[3]


def _line(label, loaded, bare, goal=""):
    line = ("%s: loaded %.2f s, without %.2f s, ratio %.3f%s (best runs: %.2f s vs %.2f s, %.3f)"
            % (label, loaded[0], bare[0], loaded[0] / bare[0], goal, loaded[1], bare[1],
               loaded[1] / bare[1]))
    if len(loaded) > 2:
        line += "; CPU %.2f s vs %.2f s, %.3f" % (loaded[2], bare[2], loaded[2] / bare[2])
    return line


# counts the Python session entries LLDB makes (see the module) into lldb.session_entries
COUNT_ENTRIES = '''\
import __main__
import lldb

lldb.session_entries = 0
_run_one_line = __main__.run_one_line


def run_one_line(local_dict, input_string):
    if input_string.startswith("lldb.debugger_unique_id"):
        lldb.session_entries += 1
    return _run_one_line(local_dict, input_string)


__main__.run_one_line = run_one_line
'''


def _adapter_cpu(pid):
    """CPU seconds of every thread of process ``pid`` so far (nanoseconds in schedstat)."""
    total = 0
    for task in os.listdir("/proc/%d/task" % pid):
        try:
            with open("/proc/%d/task/%s/schedstat" % (pid, task)) as handle:
                total += int(handle.read().split()[0])
        except OSError:  # a thread that ended
            pass
    return total / 1e9


def dap_expansion(program, init_commands, count=100, counter=None):
    """(seconds, adapter CPU seconds) of lldb-dap's ``variables`` request for the first
    ``count`` elements of ``matrices``, stopped in bench.cpp's stop_here(); with
    ``counter`` (a script that counts LLDB's Python session entries) the count instead."""
    adapter = dap_client.DapClient([lldb_harness.LLDB_VSCODE], cwd=lldb_harness.ROOT,
                                   env=lldb_harness.environment())
    try:
        commands = list(init_commands) + (["command script import " + counter] if counter else [])
        reference = lldb_harness.dap_locals(adapter, program, commands)["matrices"][
            "variablesReference"]
        if counter:
            adapter.request("evaluate", {"expression": "`script lldb.session_entries = 0",
                                         "context": "repl"})
        pid = adapter.process.pid
        start, cpu = time.perf_counter(), _adapter_cpu(pid)
        shown = adapter.request("variables", {"variablesReference": reference, "start": 0,
                                              "count": count}, timeout=600)["variables"]
        seconds, cpu = time.perf_counter() - start, _adapter_cpu(pid) - cpu
        if len(shown) != count:
            raise SystemExit("lldb-dap showed %d elements, not %d" % (len(shown), count))
        if counter:
            said = adapter.request("evaluate", {"expression": "`script print(lldb.session_entries)",
                                                "context": "repl"})["result"]
            return int(said.split()[-1])
        return seconds, cpu
    finally:
        adapter.close()


def dap_bench(program, repeat, scratch):
    counter = os.path.join(scratch, "count_entries.py")
    with open(counter, "w", encoding="utf-8") as handle:
        handle.write(COUNT_ENTRIES)
    variants = {"without": [], "loaded": [lldb_harness.IMPORT],
                "loaded, children off": [lldb_harness.IMPORT, "matrix set children off"]}
    timings = {name: [] for name in variants}
    for _ in range(repeat):
        for name, commands in variants.items():
            timings[name].append(dap_expansion(program, commands))
    found = {name: (statistics.median(s for s, _ in runs), statistics.median(c for _, c in runs))
             for name, runs in timings.items()}
    bare = found["without"]
    print("  lldb-dap (%s): expanding 100 elements of std::vector<glm::mat4>, median of %d "
          "adapters each" % (lldb_harness.LLDB_VSCODE, repeat))
    for name in variants:
        entries = dap_expansion(program, variants[name], counter=counter)
        print("    %-21s %.3f s, adapter CPU %.3f s: ratio %.2f, CPU %.2f (goal <= 2); %.1f "
              "Python session entries per element" % (name, found[name][0], found[name][1],
                                                      found[name][0] / bare[0],
                                                      found[name][1] / bare[1], entries / 100))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--lldb", default=lldb_harness.LLDB)
    options = parser.parse_args()
    program = support.build("bench.cpp", "clang++", ("-g", "-O0"))
    scratch = tempfile.mkdtemp(prefix="bench-lldb-")
    floors = {}
    for name in FLOORS:
        directory = os.path.join(scratch, name.replace(" ", "_").replace(",", ""))
        os.makedirs(directory)
        floors[name] = os.path.join(directory, "minimal_summary.py")
        with open(floors[name], "w", encoding="utf-8") as handle:
            handle.write(MINIMAL.replace("@VARIANT@", name))
    version = subprocess.run([options.lldb, "--version"], capture_output=True,
                             text=True).stdout.splitlines()[0]
    print("%s, %s, median of %d runs each" % (version, os.path.basename(program), options.repeat))

    floor_variants = {"string": STRING_SUMMARY}
    for name in FLOORS:
        floor_variants[name] = ["command script import " + floors[name]]
    found = compare(options.lldb, program, "matrices", dict({
        "without": [], "loaded": [lldb_harness.IMPORT],
        "children on": [lldb_harness.IMPORT, "matrix set children on"]}, **floor_variants),
        options.repeat, whole_only=floor_variants)
    bare = found["without"]
    print("  frame variable std::vector<glm::mat4> x 10000")
    print(_line("    whole process", whole(found["loaded"]), whole(bare), " (goal <= 0.2)"))
    print(_line("    the command alone", alone(found["loaded"]), alone(bare)))
    print(_line("    children on (synthetic children on the command line), whole process",
                whole(found["children on"]), whole(bare)))
    print(_line("    children on, the command alone", alone(found["children on"]), alone(bare)))
    print("    floors, whole process; per element, wall-clock and CPU: the time beyond "
          "the string summary's / 10000")
    string = whole(found["string"])

    def per_element(name):
        figures = whole(found[name])
        return "; %.0f us/element (CPU %.0f us)" % ((figures[0] - string[0]) / 10000 * 1e6,
                                                     (figures[2] - string[2]) / 10000 * 1e6)

    for name, label in (("string", "a string summary (-s, no Python)"),
                        ("constant", "a Python summary returning a constant"),
                        ("constant, kept", "the same, its signature stored (__signature__)"),
                        ("alone", "a minimal one-read summary"),
                        ("alone, kept", "the same, its signature stored"),
                        ("with synthetic", "the minimal beside a do-nothing synthetic provider"),
                        ("read, constant", "a summary reading the 64 bytes, returning a constant"),
                        ("read, constant, kept", "the same, its signature stored")):
        print(_line("      %s" % label, whole(found[name]), whole(bare)) + per_element(name))
    print("      the formatters" + per_element("loaded"))
    for name in ("read, constant", "read, constant, kept"):
        print(_line("    the formatters against the floor %r (issue 21.8, goal <= 1.08), whole "
                    "process" % name, whole(found["loaded"]), whole(found[name])))

    if shutil.which(lldb_harness.LLDB_VSCODE) and options.lldb == lldb_harness.LLDB:
        dap_bench(program, options.repeat, scratch)
    else:
        print("  lldb-dap: %s not found, or another LLDB: not measured" % lldb_harness.LLDB_VSCODE)

    found = compare(options.lldb, program, "plain_array", {
        "without": [], "loaded": [lldb_harness.IMPORT]}, options.repeat)
    print("  frame variable of 10000 plain structs (Plain plain_array[10000])")
    print(_line("    the command alone", alone(found["loaded"]), alone(found["without"]),
                " (goal <= 1.05)"))
    print(_line("    whole process", whole(found["loaded"]), whole(found["without"])))


if __name__ == "__main__":
    main()
