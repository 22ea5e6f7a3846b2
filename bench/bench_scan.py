"""Benchmarks of `matrix scan` (issue 11 item 6): ratios measured side by side in one run.

    python3 bench/bench_scan.py [--size N] [--print-size N] [--repeat R] [--debugger gdb|lldb]
                                [--remote-only]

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
4. the same scan over the remote protocol against the local one, in every GDB and LLDB found:
   GDB 13 and 18 through gdbserver over a pipe (`target remote | gdbserver - PROG`: gdbserver
   listens on every interface when given a port) and, where `unshare -n` works (root), over
   TCP inside a private network namespace that has only its own loopback; LLDB (16, or
   MATRIX_LLDB's) through `lldb-server gdbserver 127.0.0.1:PORT`, which honours the address.
   Every server and inferior is killed after its run.  --remote-only runs only these;
5. `matrix scan big --json` (every element's record, JSON Lines) against `matrix scan big`,
   both with numpy (no goal yet: what the Transform view pays for every element).

Every run first scans a small array untimed, so numpy's one-time import is not counted.

Runs alternate so drift on a shared machine hits every variant; figures are medians, as wall
time and as the CPU time of the debugger process (steadier on a loaded machine; LLDB's
ReadMemory works in lldb-server, outside it, but the scan of a live local process reads
/proc/PID/mem itself).
"""

import argparse
import contextlib
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path[:0] = [ROOT, os.path.join(ROOT, "tests"), os.path.join(ROOT, "tests", "gdb"),
                os.path.join(ROOT, "tests", "lldb")]

import gdb_harness  # noqa: E402
import lldb_harness  # noqa: E402
import scan_fixture  # noqa: E402
import sessions_fixture  # noqa: E402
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


# inside `unshare -n`: the loopback up, gdbserver ($1) on it with the program ($2, $3), then
# the debugger (the rest), then the server killed
NAMESPACE = ('ip link set lo up && { "$1" 127.0.0.1:%d "$2" "$3" >/dev/null 2>&1 & '
             'server=$!; shift 3; "$@"; status=$?; kill -9 $server 2>/dev/null; wait; '
             'exit $status; }')
NAMESPACE_PORT = 2345  # the namespace's own loopback: no port of the machine


def private_network():
    """Whether `unshare -n` works here (root, with ip(8)): None, or why not."""
    if shutil.which("unshare") is None or shutil.which("ip") is None:
        return "no unshare or ip"
    tried = subprocess.run(["unshare", "-n", "ip", "link", "set", "lo", "up"],
                           capture_output=True, text=True)
    return None if tried.returncode == 0 else (tried.stderr.strip() or "unshare -n failed")


def _gdb_arguments(gdb, program, size, settings, remote, script):
    """(the command line, its prefix) of GDB for a run: locally, over a pipe ("pipe") or
    over TCP in a private network namespace ("namespace")."""
    arguments = [gdb, "-nx", "-batch", "-iex", "set debuginfod enabled off",
                 "-iex", "set sysroot /", "-iex", "source " + gdb_harness.LOAD]
    start = {None: ["break stop_here", "run %d" % size],
             "pipe": ["target remote | %s - %s %d" % (_gdbserver(), program, size)],
             "namespace": ["target remote 127.0.0.1:%d" % NAMESPACE_PORT]}[remote]
    if remote:
        start += ["break stop_here", "continue"]
    for line in list(settings) + start + ["up", "source " + script, "kill"]:
        arguments += ["-ex", line]
    arguments.append(program)
    if remote != "namespace":
        return arguments
    return ["unshare", "-n", "sh", "-c", NAMESPACE % NAMESPACE_PORT, "sh", _gdbserver(),
            program, str(size)] + arguments


@contextlib.contextmanager
def _lldb_server(program, size):
    """The port of an lldb-server gdbserver on 127.0.0.1 running ``program size``; the
    server and its inferior are killed at the end."""
    port = sessions_fixture.free_port()
    with sessions_fixture.started(lldb_harness.lldb_server() + [
            "gdbserver", "127.0.0.1:%d" % port, "--", program, str(size)],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL) as server:
        sessions_fixture.wait_listening(port)
        sessions_fixture.remember_below(server)
        yield port


def one_run(debugger, program, size, command, hide_numpy, settings=(), remote=None,
            gdb=None):
    """(seconds, peak extra bytes, CPU seconds) of ``command`` in one debugger session;
    ``remote``: None (the debugger runs the program), "pipe" or "namespace" (GDB),
    "lldb-server" (LLDB)."""
    env = dict(scan_fixture.HIDDEN if hide_numpy else scan_fixture.WITH_NUMPY)
    with contextlib.ExitStack() as stack:
        if debugger == "gdb":
            script = _script(GDB_RUN, command)
            arguments = _gdb_arguments(gdb or gdb_harness.gdb13(), program, size, settings,
                                       remote, script)
            environment = gdb_harness.environment(env)
        else:
            script = _script(LLDB_RUN, command)
            start = ["settings set target.run-args %d" % size, "breakpoint set -n stop_here",
                     "run"]
            if remote:
                port = stack.enter_context(_lldb_server(program, size))
                start = ["gdb-remote 127.0.0.1:%d" % port, "breakpoint set -n stop_here",
                         "continue"]
            arguments = [lldb_harness.LLDB, "--no-lldbinit", "-b", "-o", lldb_harness.IMPORT]
            for line in list(settings) + start + ["up", "script exec(open(%r).read())" % script,
                                                  # LLDB 16 drops what the command that first
                                                  # imports numpy prints: print from the next
                                                  "script print(bench_line)", "process kill"]:
                arguments += ["-o", line]
            arguments.append(program)
            environment = lldb_harness.environment(env)
        finished = subprocess.run(arguments, capture_output=True, text=True, env=environment,
                                  start_new_session=True, timeout=1800)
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


def local_figures(debugger, program, size, print_size, repeat):
    """Figures 1, 2, 3 and 5; the local numpy scan's (seconds, memory, CPU seconds)."""
    vector_bytes = size * 64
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
    }, repeat)
    numpy_seconds, numpy_memory, numpy_cpu = figures["numpy"]
    pure_seconds, pure_memory, pure_cpu = figures["pure"]
    print_cpu = figures["print"][2] * size / print_size
    print_seconds = figures["print"][0] * size / print_size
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


def _remote_variants(debugger):
    """{name: (label, one_run's remote, its gdb)}, and notes on what cannot run here."""
    scan = ("matrix scan big", False, [])
    variants, notes = {}, []
    if debugger == "lldb":
        if lldb_harness.lldb_server() is None:
            return {}, ["no lldb-server: no remote figure"]
        return {"local": ("locally", scan + (None,)),
                "remote": ("over lldb-server on 127.0.0.1", scan + ("lldb-server",))}, notes
    namespace = private_network()
    for name, find in sorted(gdb_harness.GDBS.items()):
        gdb = find()
        if gdb is None:
            notes.append("%s not found" % name)
            continue
        variants[name + " local"] = ("%s locally" % name, scan + (None, gdb))
        if _gdbserver() is None:
            continue
        variants[name + " pipe"] = ("%s over gdbserver, a pipe" % name, scan + ("pipe", gdb))
        if namespace is None:
            variants[name + " tcp"] = ("%s over gdbserver, TCP in a private network "
                                       "namespace" % name, scan + ("namespace", gdb))
    if _gdbserver() is None:
        notes.append("no gdbserver: no remote figure")
    elif namespace is not None:
        notes.append("no TCP figure: %s" % namespace)
    return variants, notes


def remote_figures(debugger, program, size, repeat):
    """Figure 4: each remote scan against the same debugger's local one."""
    variants, notes = _remote_variants(debugger)
    figures = median_runs(debugger, program, size,
                          {name: variant for name, (_, variant) in variants.items()}, repeat)
    print("  4. over the remote protocol vs the same scan locally (wall; CPU time of the "
          "debugger process):")
    for name, (label, _) in variants.items():
        local = figures[name.split()[0] + " local" if debugger == "gdb" else "local"]
        seconds, _, cpu = figures[name]
        print("     %s: %.2f s (CPU %.2f s)%s" % (
            label, seconds, cpu, "" if figures[name] is local else
            ": ratio %.1f" % (seconds / local[0])))
    for note in notes:
        print("     (%s)" % note)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=1000000)
    parser.add_argument("--print-size", type=int)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--debugger", action="append", choices=("gdb", "lldb"))
    parser.add_argument("--remote-only", action="store_true")
    options = parser.parse_args()
    size, print_size = options.size, options.print_size or options.size
    for debugger in options.debugger or ("gdb", "lldb"):
        program = support.build("scan.cpp", "g++" if debugger == "gdb" else "clang++")
        print("%s, std::vector<glm::mat4> x %d (%.0f MB), median of %d runs:" % (
            debugger, size, size * 64 / 1e6, options.repeat))
        if not options.remote_only:
            local_figures(debugger, program, size, print_size, options.repeat)
        remote_figures(debugger, program, size, options.repeat)


if __name__ == "__main__":
    main()
