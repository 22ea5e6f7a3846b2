"""Benchmarks of the GDB printers (issue 13, item 7): ratios measured side by side in one run.

    python3 bench/bench_gdb.py [--repeat N] [--gdb PATH ...]

1. `print matrices`, a std::vector<glm::mat4> of 10 000, with `set print
   elements unlimited`: the printers loaded vs not (goal: the print alone
   <= 0.12; GDB's own form of glm is slow to print), timed inside GDB around
   the print alone and as the whole process.
2. The lookup's cost on values that are no matrix: `print plain_array`, 10 000
   plain structs (30 000 values GDB asks the lookup about), with the
   collection in gdb.pretty_printers vs without it (goal: <= 1.02), timed
   inside one GDB, 15 rounds alternating, in each of N GDB processes; and our
   lookup's cost against libstdc++'s own printers' on the same values (each
   alone, less the time with neither; issue 21.8's goal <= 0.5: 0.43-0.47
   before structural recognition, issue 17.8).

For scale, (1) is also measured with the floor of issue 21.8: a minimal
printer whose lookup answers glm::mat4 by its name and whose to_string reads
the 64 bytes (Value.bytes where GDB has it, GDB 15+, else read_memory: the
cheapest read each GDB offers, the one our printers use) and returns a
constant string -- what any Python printer that reads the matrix costs on
this machine (goal: ours <= 1.25x it, the whole process); (2) with a
do-nothing lookup, a gdb.printing.PrettyPrinter and a plain function that
return None: what GDB's call into Python costs any lookup (ours is a
function).

Runs alternate so drift on a shared machine hits every variant; the figures
are medians, of wall-clock seconds and of CPU seconds (GDB's and its
children's), which other processes on a shared machine disturb less.  Each
variant runs once unmeasured first, with Python's bytecode cache allowed
(PYTHONDONTWRITEBYTECODE unset), so the figures are those of every GDB start
but the first, not of compiling our sources.
"""

import argparse
import os
import resource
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
import gdb
HAS_BYTES = hasattr(gdb.Value, "bytes")
class Minimal:
    def __init__(self, value):
        self.value = value
    def to_string(self):
        if HAS_BYTES:
            data = self.value.bytes
        else:
            data = bytes(gdb.selected_inferior().read_memory(int(self.value.address), 64))
        return "T=(1, 2, 3) R[xyz]=(0, 0, 0) S=(1, 1, 1)" if len(data) == 64 else "?"
def lookup(value):
    if value.type.strip_typedefs().tag == "glm::mat<4, 4, float, (glm::qualifier)0>":
        return Minimal(value)
gdb.pretty_printers.append(lookup)
"""

TIMED_PRINT = ("python import time; _start = time.perf_counter(); _cpu = time.process_time(); "
               "gdb.execute('print %s', to_string=True); "
               "print('print-seconds %%.4f %%.4f' %% (time.perf_counter() - _start, "
               "time.process_time() - _cpu))")

# (2) inside one GDB with the printers loaded: the print with the collection in
# gdb.pretty_printers, without it, and with a do-nothing lookup in its place,
# round after round; a print of 0.1 s varies more from one GDB process to the next
# than the lookup costs
LOOKUP_ROUNDS = """\
import statistics, time
import gdb, gdb.printing
class DoNothing(gdb.printing.PrettyPrinter):
    def __call__(self, value):
        return None
def do_nothing(value):
    return None
ours = [printer for printer in gdb.pretty_printers if getattr(printer, "name", None) == "matrix"][0]
# libstdc++'s own printers, registered on the objfiles GDB auto-loaded them for
theirs = [(holder, printer) for holder in gdb.objfiles() + gdb.progspaces()
          for printer in holder.pretty_printers
          if (getattr(printer, "name", None) or "").startswith("libstdc++")]
variants = {"without": (None, True), "loaded": (ours, True),
            "do-nothing": (DoNothing("do-nothing"), True),
            "do-nothing function": (do_nothing, True),
            "neither": (None, False), "ours alone": (ours, False)}
if not theirs:
    del variants["neither"], variants["ours alone"]
times = {name: ([], []) for name in variants}
gdb.pretty_printers.remove(ours)
for _ in range(ROUNDS):
    for name, (printer, with_theirs) in variants.items():
        if printer is not None:
            gdb.pretty_printers.insert(0, printer)
        if not with_theirs:
            for holder, their_printer in theirs:
                holder.pretty_printers.remove(their_printer)
        start, cpu = time.perf_counter(), time.process_time()
        gdb.execute("print plain_array", to_string=True)
        times[name][0].append(time.perf_counter() - start)
        times[name][1].append(time.process_time() - cpu)
        if printer is not None:
            gdb.pretty_printers.remove(printer)
        if not with_theirs:
            for holder, their_printer in theirs:
                holder.pretty_printers.insert(0, their_printer)
for name, (wall, cpu) in times.items():
    print("lookup-rounds %s %.5f %.5f" % (name, statistics.median(wall), statistics.median(cpu)))
"""


def _environment():
    """The harness's environment, Python's bytecode cache allowed (see the module)."""
    env = gdb_harness.environment()
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    return env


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
    start, cpu = time.perf_counter(), _children_cpu()
    finished = subprocess.run(arguments, capture_output=True, text=True, env=_environment())
    whole, whole_cpu = time.perf_counter() - start, _children_cpu() - cpu
    printed = [line for line in finished.stdout.splitlines() if line.startswith("print-seconds")]
    if not printed:
        raise SystemExit("gdb failed:\n" + finished.stdout[-2000:] + finished.stderr[-2000:])
    return (whole, float(printed[0].split()[1]), whole_cpu, float(printed[0].split()[2]))


def _children_cpu():
    """CPU seconds (user + system) of the finished child processes and theirs."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def compare(gdb, program, expression, repeat, scripts):
    """{variant: (median whole-process seconds, median print seconds, the same in CPU seconds)}.

    CPU seconds count what the variant costs with less of the noise other
    processes on a shared machine add to wall-clock seconds.
    """
    timings = {name: [] for name in scripts}
    for script in scripts.values():  # unmeasured: the bytecode cache filled
        one_run(gdb, program, expression, script)
    for _ in range(repeat):
        for name, script in scripts.items():
            timings[name].append(one_run(gdb, program, expression, script))
    return {name: tuple(statistics.median(run[index] for run in runs) for index in range(4))
            for name, runs in timings.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--gdb", action="append")
    options = parser.parse_args()
    gdbs = options.gdb or [path for path in (gdb_harness.gdb13(), gdb_harness.gdb18()) if path]
    program = support.build("bench.cpp")
    scratch = tempfile.mkdtemp()
    minimal = os.path.join(scratch, "minimal_printer.py")
    with open(minimal, "w") as handle:
        handle.write(MINIMAL_PRINTER)
    lookup_rounds = os.path.join(scratch, "lookup_rounds.py")
    with open(lookup_rounds, "w") as handle:
        handle.write(LOOKUP_ROUNDS.replace("ROUNDS", "15"))
    for gdb in gdbs:
        version = subprocess.run([gdb, "--version"], capture_output=True,
                                 text=True).stdout.splitlines()[0]
        print("%s (%s), median of %d runs each" % (version, gdb, options.repeat))
        vector = compare(gdb, program, "matrices", options.repeat,
                         {"without": None, "loaded": gdb_harness.LOAD, "minimal": minimal})
        print("  print std::vector<glm::mat4> x 10000 (goal: the print alone <= 0.12):")
        for name in ("loaded", "minimal"):
            print("    %-8s %s" % (name, _ratios(vector[name], vector["without"], "%.2f")))
        print("    loaded against the minimal printer (issue 21.8, goal: the whole process "
              "<= 1.25): %s" % _ratios(vector["loaded"], vector["minimal"], "%.2f"))
        plain = lookup_cost(gdb, program, lookup_rounds, options.repeat)
        print("  print 10000 plain structs, 15 rounds in each of %d GDBs (goal <= 1.02):"
              % options.repeat)
        for name in ("loaded", "do-nothing", "do-nothing function"):
            print("    %-19s %.4f s vs %.4f s: ratio %.3f (CPU %.3f)"
                  % (name, plain[name][0], plain["without"][0],
                     plain[name][0] / plain["without"][0], plain[name][1] / plain["without"][1]))
        if "neither" in plain:
            # issue 17.8: our lookup's cost against libstdc++'s own on the same values
            ours_cost = [plain["ours alone"][i] - plain["neither"][i] for i in (0, 1)]
            their_cost = [plain["without"][i] - plain["neither"][i] for i in (0, 1)]
            print("    our lookup against libstdc++'s (each alone, less neither; goal <= 0.5): "
                  "ratio %.2f (CPU %.2f)" % (ours_cost[0] / their_cost[0], ours_cost[1] / their_cost[1]))
        else:
            print("    libstdc++'s printers are not loaded here: no comparison with them")


def lookup_cost(gdb, program, script, repeat):
    """{variant: (median wall-clock s, median CPU s)} of `print plain_array` in LOOKUP_ROUNDS."""
    arguments = [gdb, "-nx", "-batch", "-iex", "set debuginfod enabled off"]
    for command in gdb_harness.SYSTEM_PRINTERS:
        arguments += ["-iex", command]
    arguments += ["-iex", "source " + gdb_harness.LOAD, "-ex", "set print elements unlimited",
                  "-ex", "set print repeats unlimited", "-ex", "set max-value-size unlimited",
                  "-ex", "break stop_here", "-ex", "run",
                  "-ex", "up", "-ex", "source " + script, program]
    found = {}
    for _ in range(repeat):
        finished = subprocess.run(arguments, capture_output=True, text=True,
                                  env=_environment())
        lines = [line.split() for line in finished.stdout.splitlines()
                 if line.startswith("lookup-rounds")]
        if not lines:
            raise SystemExit("gdb failed:\n" + finished.stdout[-2000:] + finished.stderr[-2000:])
        for words in lines:
            name, wall, cpu = " ".join(words[1:-2]), words[-2], words[-1]
            found.setdefault(name, []).append((float(wall), float(cpu)))
    return {name: (statistics.median(w for w, _ in runs), statistics.median(c for _, c in runs))
            for name, runs in found.items()}


def _ratios(figures, bare, number):
    """The print alone and the whole process against ``bare``, wall-clock and CPU seconds."""
    parts = []
    for label, wall, cpu in (("the print alone", 1, 3), ("whole process", 0, 2)):
        parts.append(("%s " + number + " s vs " + number + " s: ratio %.3f (CPU %.3f)")
                     % (label, figures[wall], bare[wall], figures[wall] / bare[wall],
                        figures[cpu] / bare[cpu]))
    return "; ".join(parts)


if __name__ == "__main__":
    main()
