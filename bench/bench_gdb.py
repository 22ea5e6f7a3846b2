"""Benchmarks of the GDB printers (issue item 10): ratios measured side by side in one run.

    python3 bench/bench_gdb.py [--repeat N] [--gdb PATH ...]

1. `print matrices`, a std::vector<glm::mat4> of 10 000, with `set print
   elements unlimited`: the whole GDB process with the printers loaded vs
   without them (goal: <= 0.2; GDB's own form of glm is slow to print).
2. The lookup's cost on values that are no matrix: `print plain_array`, 10 000
   plain structs, loaded vs not loaded (goal: <= 1.05), timed inside GDB
   around the print alone and as the whole process.

Runs alternate loaded and unloaded so drift on a shared machine hits both;
the figures are medians.
"""

import argparse
import os
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests"))
sys.path.insert(0, os.path.join(ROOT, "tests", "gdb"))

import gdb_harness  # noqa: E402
import support  # noqa: E402

TIMED_PRINT = ("python import time; _start = time.perf_counter(); "
               "gdb.execute('print %s', to_string=True); "
               "print('print-seconds %%.4f' %% (time.perf_counter() - _start))")


def one_run(gdb, program, expression, loaded):
    arguments = [gdb, "-nx", "-batch", "-iex", "set debuginfod enabled off"]
    for command in gdb_harness.SYSTEM_PRINTERS:
        arguments += ["-iex", command]
    if loaded:
        arguments += ["-iex", "source " + gdb_harness.LOAD]
    arguments += ["-ex", "set print elements unlimited", "-ex", "set print repeats unlimited",
                  "-ex", "set max-value-size unlimited",
                  "-ex", "break stop_here", "-ex", "run", "-ex", "up",
                  "-ex", TIMED_PRINT % expression, program]
    start = time.perf_counter()
    finished = subprocess.run(arguments, capture_output=True, text=True,
                              env=gdb_harness.environment())
    whole = time.perf_counter() - start
    printed = [line for line in finished.stdout.splitlines() if line.startswith("print-seconds")]
    if not printed:
        raise SystemExit("gdb failed:\n" + finished.stdout[-2000:] + finished.stderr[-2000:])
    return whole, float(printed[0].split()[1])


def compare(gdb, program, expression, repeat):
    timings = {True: [], False: []}
    for _ in range(repeat):
        for loaded in (False, True):
            timings[loaded].append(one_run(gdb, program, expression, loaded))
    median = {loaded: (statistics.median(w for w, _ in runs), statistics.median(p for _, p in runs))
              for loaded, runs in timings.items()}
    return median[True], median[False]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--gdb", action="append")
    options = parser.parse_args()
    gdbs = options.gdb or [path for path in (gdb_harness.gdb13(), gdb_harness.gdb18()) if path]
    program = support.build("bench.cpp")
    for gdb in gdbs:
        version = subprocess.run([gdb, "--version"], capture_output=True,
                                 text=True).stdout.splitlines()[0]
        print("%s (%s), median of %d runs each" % (version, gdb, options.repeat))
        (loaded, loaded_print), (bare, bare_print) = compare(gdb, program, "matrices",
                                                             options.repeat)
        print("  print std::vector<glm::mat4> x 10000, whole process: loaded %.2f s, "
              "without %.2f s, ratio %.3f (goal <= 0.2)" % (loaded, bare, loaded / bare))
        print("      the print alone: loaded %.2f s, without %.2f s, ratio %.3f"
              % (loaded_print, bare_print, loaded_print / bare_print))
        (loaded, loaded_print), (bare, bare_print) = compare(gdb, program, "plain_array",
                                                             options.repeat)
        print("  print 10000 plain structs, the print alone: loaded %.3f s, without %.3f s, "
              "ratio %.3f (goal <= 1.05)" % (loaded_print, bare_print, loaded_print / bare_print))
        print("      whole process: loaded %.2f s, without %.2f s, ratio %.3f"
              % (loaded, bare, loaded / bare))


if __name__ == "__main__":
    main()
