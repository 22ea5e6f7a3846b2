"""Benchmarks of the GDB printers (issue item 10): ratios measured side by side in one run.

    python3 bench/bench_gdb.py [--repeat N] [--gdb PATH ...]

1. `print matrices`, a std::vector<glm::mat4> of 10 000, with `set print
   elements unlimited`: the whole GDB process with the printers loaded vs
   without them (goal: <= 0.2; GDB's own form of glm is slow to print).
2. The lookup's cost on values that are no matrix: `print plain_array`, 10 000
   plain structs, loaded vs not loaded (goal: <= 1.05), timed inside GDB
   around the print alone and as the whole process.

For scale, (1) is also measured with a minimal one-read printer (one
read_memory, struct.unpack, the translation only): the floor any printer
that reads the matrix can reach on this machine.

Runs alternate so drift on a shared machine hits every variant; the figures
are medians.
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests"))
sys.path.insert(0, os.path.join(ROOT, "tests", "gdb"))

import gdb_harness  # noqa: E402
import support  # noqa: E402

MINIMAL_PRINTER = """\
import gdb, struct
class Minimal:
    def __init__(self, value):
        self.value = value
    def to_string(self):
        data = gdb.selected_inferior().read_memory(int(self.value.address), 64)
        numbers = struct.unpack("16f", bytes(data))
        return "T=(%g, %g, %g)" % numbers[12:15]
def lookup(value):
    value_type = value.type.strip_typedefs()
    if value_type.code == gdb.TYPE_CODE_STRUCT and (value_type.tag or "").startswith("glm::mat<4"):
        return Minimal(value)
gdb.pretty_printers.append(lookup)
"""

TIMED_PRINT = ("python import time; _start = time.perf_counter(); "
               "gdb.execute('print %s', to_string=True); "
               "print('print-seconds %%.4f' %% (time.perf_counter() - _start))")


def one_run(gdb, program, expression, script):
    arguments = [gdb, "-nx", "-batch", "-iex", "set debuginfod enabled off"]
    for command in gdb_harness.SYSTEM_PRINTERS:
        arguments += ["-iex", command]
    if script:
        arguments += ["-iex", "source " + script]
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


def compare(gdb, program, expression, repeat, scripts):
    """{variant: (median whole-process seconds, median print seconds)}."""
    timings = {name: [] for name in scripts}
    for _ in range(repeat):
        for name, script in scripts.items():
            timings[name].append(one_run(gdb, program, expression, script))
    return {name: (statistics.median(w for w, _ in runs), statistics.median(p for _, p in runs))
            for name, runs in timings.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--gdb", action="append")
    options = parser.parse_args()
    gdbs = options.gdb or [path for path in (gdb_harness.gdb13(), gdb_harness.gdb18()) if path]
    program = support.build("bench.cpp")
    minimal = os.path.join(tempfile.mkdtemp(), "minimal_printer.py")
    with open(minimal, "w") as handle:
        handle.write(MINIMAL_PRINTER)
    for gdb in gdbs:
        version = subprocess.run([gdb, "--version"], capture_output=True,
                                 text=True).stdout.splitlines()[0]
        print("%s (%s), median of %d runs each" % (version, gdb, options.repeat))
        vector = compare(gdb, program, "matrices", options.repeat,
                         {"without": None, "loaded": gdb_harness.LOAD, "minimal": minimal})
        bare = vector["without"]
        print("  print std::vector<glm::mat4> x 10000 (goal <= 0.2, whole process):")
        for name in ("loaded", "minimal"):
            whole, alone = vector[name]
            print("    %-8s whole process %.2f s vs %.2f s: ratio %.3f; the print alone "
                  "%.2f s vs %.2f s: ratio %.3f" % (name, whole, bare[0], whole / bare[0],
                                                   alone, bare[1], alone / bare[1]))
        plain = compare(gdb, program, "plain_array", options.repeat,
                        {"without": None, "loaded": gdb_harness.LOAD})
        (whole, alone), bare = plain["loaded"], plain["without"]
        print("  print 10000 plain structs (goal <= 1.05): the print alone %.3f s vs %.3f s: "
              "ratio %.3f; whole process %.2f s vs %.2f s: ratio %.3f"
              % (alone, bare[1], alone / bare[1], whole, bare[0], whole / bare[0]))


if __name__ == "__main__":
    main()
