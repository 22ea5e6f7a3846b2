"""Benchmarks of `matrix scan` (issue 11 item 6): ratios measured side by side in one run.

    python3 bench/bench_scan.py [--size N] [--print-size N] [--repeat R] [--debugger gdb|lldb]

On tests/fixtures/scan.cpp's `big`, a std::vector<glm::mat4> of N (default 1 000 000)
elements with planted anomalies, in GDB 13 and LLDB 16, timed inside the debugger around the
command alone:

1. `matrix scan big` (numpy) vs printing the vector with the printers loaded -- GDB
   `print big` with `set print elements unlimited`, LLDB `frame variable big` with
   `target.max-children-count` at N -- (goal <= 0.05).  The print is timed on the first
   --print-size elements (default N) and the ratio is per element;
2. the numpy path vs the pure-Python path (numpy hidden with tests/shims/no-numpy) in the same
   debugger (goal: numpy >= 20x faster);
3. the debugger's peak extra resident memory during the scan (its high-water mark reset
   through /proc/self/clear_refs just before) against the vector's byte size (goal <= 3x);
4. GDB: the same scan over the remote protocol (`target remote | gdbserver - PROG`, a pipe:
   gdbserver listens on every interface when given a port) against the local one;
5. `matrix scan big --json` (every element's record, JSON Lines) against `matrix scan big`,
   both with numpy (no goal yet: what the Transform view pays for every element).

Every run first scans a small array untimed, so numpy's one-time import is not counted.

Runs alternate so drift on a shared machine hits every variant; figures are medians, as wall
time and as the CPU time of the debugger process (steadier on a loaded machine; LLDB's
ReadMemory works in lldb-server, outside it, but the scan of a live local process reads
/proc/PID/mem itself).
"""

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [os.path.join(ROOT, "tests"), os.path.join(ROOT, "tests", "gdb"),
                os.path.join(ROOT, "tests", "lldb")]

import gdb_harness  # noqa: E402
import lldb_harness  # noqa: E402
import scan_fixture  # noqa: E402
import support  # noqa: E402

# run inside the debugger's Python: COMMAND timed alone, and the peak extra memory
MEASURE = """\
import time
def _status(field):
    with open('/proc/self/status') as handle:
        for line in handle:
            if line.startswith(field):
                return int(line.split()[1]) * 1024
def _measure(run, command):
    base = _status('VmRSS:')
    with open('/proc/self/clear_refs', 'w') as handle:
        handle.write('5')  # reset VmHWM to the current RSS
    start, cpu = time.perf_counter(), time.process_time()
    output = run(command)
    seconds, cpu = time.perf_counter() - start, time.process_time() - cpu
    global bench_line
    bench_line = 'BENCH seconds %.4f peak-extra %d cpu %.4f output-lines %d' % (
        seconds, _status('VmHWM:') - base, cpu, output.count(chr(10)))
"""

# each run first scans a 64-element array untimed: numpy's import (about 0.1 s and 20 MB,
# once per debugger session) is not part of the figures
GDB_RUN = """
import gdb
gdb.execute('matrix scan array', to_string=True)
_measure(lambda command: gdb.execute(command, to_string=True), %r)
print(bench_line)
"""

LLDB_RUN = """
import lldb
def _run(command):
    result = lldb.SBCommandReturnObject()
    lldb.debugger.GetCommandInterpreter().HandleCommand(command, result)
    return (result.GetOutput() or '') + (result.GetError() or '')
_run('matrix scan array')
_measure(_run, %r)
"""


def _script(body, command):
    handle = tempfile.NamedTemporaryFile("w", suffix=".py", delete=False)
    handle.write(MEASURE + body % command)
    handle.close()
    return handle.name


def _gdbserver():
    for candidate in ("gdbserver", os.path.join(os.environ.get("MATRIX_GDB18_VENV", "/opt/gdb18"),
                                                "bin", "gdbserver")):
        if shutil.which(candidate):
            return shutil.which(candidate)
    return None


def one_run(debugger, program, size, command, hide_numpy, settings=(), remote=False):
    env = dict(scan_fixture.HIDDEN if hide_numpy else scan_fixture.WITH_NUMPY)
    if debugger == "gdb":
        script = _script(GDB_RUN, command)
        arguments = [gdb_harness.gdb13(), "-nx", "-batch", "-iex", "set debuginfod enabled off",
                     "-iex", "set sysroot /", "-iex", "source " + gdb_harness.LOAD]
        start = ["target remote | %s - %s %d" % (_gdbserver(), program, size), "break stop_here",
                 "continue"] if remote else ["break stop_here", "run %d" % size]
        for line in list(settings) + start + ["up", "source " + script]:
            arguments += ["-ex", line]
        arguments.append(program)
        environment = gdb_harness.environment(env)
    else:
        script = _script(LLDB_RUN, command)
        arguments = [lldb_harness.LLDB, "--no-lldbinit", "-b", "-o", lldb_harness.IMPORT]
        for line in list(settings) + ["settings set target.run-args %d" % size,
                                      "breakpoint set -n stop_here", "run", "up",
                                      "script exec(open(%r).read())" % script,
                                      # LLDB 16 drops what the command that first imports
                                      # numpy prints: print from the next one
                                      "script print(bench_line)"]:
            arguments += ["-o", line]
        arguments.append(program)
        environment = lldb_harness.environment(env)
    finished = subprocess.run(arguments, capture_output=True, text=True, env=environment)
    os.unlink(script)
    found = [line.split() for line in finished.stdout.splitlines() if line.startswith("BENCH ")]
    if not found:
        raise SystemExit("%s failed:\n%s%s" % (debugger, finished.stdout[-2000:],
                                               finished.stderr[-2000:]))
    return float(found[0][2]), int(found[0][4]), float(found[0][6])


def median_runs(debugger, program, size, variants, repeat):
    """{name: (median seconds, median peak extra bytes, median CPU seconds of the debugger
    process)} over ``repeat`` alternating runs."""
    runs = {name: [] for name in variants}
    for _ in range(repeat):
        for name, variant in variants.items():
            runs[name].append(one_run(debugger, program, size, *variant))
    return {name: tuple(statistics.median(run[part] for run in found) for part in range(3))
            for name, found in runs.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=1000000)
    parser.add_argument("--print-size", type=int)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--debugger", action="append", choices=("gdb", "lldb"))
    options = parser.parse_args()
    size, print_size = options.size, options.print_size or options.size
    vector_bytes = size * 64
    for debugger in options.debugger or ("gdb", "lldb"):
        program = support.build("scan.cpp", "g++" if debugger == "gdb" else "clang++")
        if debugger == "gdb":
            printing = ("print big", False, ["set print elements %d" % print_size,
                                             "set print repeats unlimited",
                                             "set max-value-size unlimited"])
        else:
            printing = ("frame variable big", False,
                        ["settings set target.max-children-count %d" % print_size])
        figures = median_runs(debugger, program, size, {
            "numpy": ("matrix scan big", False, []),
            "pure": ("matrix scan big", True, []),
            "print": printing,
            "json": ("matrix scan big --json", False, []),
        }, options.repeat)
        numpy_seconds, numpy_memory, numpy_cpu = figures["numpy"]
        pure_seconds, pure_memory, pure_cpu = figures["pure"]
        print_cpu = figures["print"][2] * size / print_size
        print_seconds = figures["print"][0] * size / print_size
        print("%s, std::vector<glm::mat4> x %d (%.0f MB), median of %d runs:" % (
            debugger, size, vector_bytes / 1e6, options.repeat))
        print("  1. matrix scan (numpy) %.2f s vs printing every element %.1f s%s: ratio %.4f "
              "(goal <= 0.05)" % (numpy_seconds, print_seconds,
                                  "" if print_size == size else
                                  " (%.1f s for %d, per element)" % (figures["print"][0],
                                                                     print_size),
                                  numpy_seconds / print_seconds))
        print("     CPU time of the debugger process: %.2f s vs %.1f s: ratio %.4f" % (
            numpy_cpu, print_cpu, numpy_cpu / print_cpu))
        print("  2. numpy %.2f s vs pure Python %.2f s: numpy %.1fx faster (goal >= 20x); "
              "CPU time %.2f s vs %.2f s: %.1fx" % (numpy_seconds, pure_seconds,
                                                   pure_seconds / numpy_seconds, numpy_cpu,
                                                   pure_cpu, pure_cpu / numpy_cpu))
        print("  3. peak extra memory during the scan: numpy %.1f MB = %.2fx the vector, pure "
              "Python %.1f MB = %.2fx (goal <= 3x)" % (
                  numpy_memory / 1e6, numpy_memory / vector_bytes, pure_memory / 1e6,
                  pure_memory / vector_bytes))
        json_seconds, _, json_cpu = figures["json"]
        print("  5. matrix scan --json %.2f s vs matrix scan %.2f s: ratio %.1f; CPU time "
              "%.2f s vs %.2f s" % (json_seconds, numpy_seconds, json_seconds / numpy_seconds,
                                    json_cpu, numpy_cpu))
        if debugger == "gdb" and _gdbserver() is not None:
            remote = median_runs(debugger, program, size, {
                "remote": ("matrix scan big", False, [], True)}, options.repeat)["remote"]
            print("  4. over gdbserver (a pipe) %.2f s vs locally %.2f s: ratio %.1f; CPU time "
                  "of GDB %.2f s vs %.2f s" % (remote[0], numpy_seconds,
                                               remote[0] / numpy_seconds, remote[2], numpy_cpu))


if __name__ == "__main__":
    main()
