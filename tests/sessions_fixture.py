"""Real debugging sessions for both debuggers' tests: a running process and its core.

tests/fixtures/sessions.cpp writes "ready PID", waits for SIGUSR1, then changes every
matrix but live's first 64 to translate(7, 8, 9), writes "changed" and waits to be killed.  Every process
started here runs in its own process group and is killed (the group, by its id) when
the context ends, whatever happened.
"""

import contextlib
import os
import shutil
import signal
import subprocess
import time

import pytest

import support
from debugger_common import readout

SOURCE = "sessions.cpp"
KEPT_COUNT = 1024  # kept_out: matrices in MADV_DONTDUMP pages
GDBSERVER_CANDIDATES = ("gdbserver", "/opt/gdb18/bin/gdbserver")
CORE_NUMBERS = "  translation    min (1, 2, 3)  max (1, 2, 3)"  # before SIGUSR1: translate(1, 2, 3)
# a connection that dies after its server has sent this many bytes (tests/cut_connection.py):
# past the start of a session (tens of kB), well before the end of a 400000-element scan
CUT_CONNECTION = os.path.join(os.path.dirname(os.path.abspath(__file__)), "cut_connection.py")
CUT_AFTER = 2000000
KEPT_OUT = "matrix scan kept_out --count %d --limit 1" % KEPT_COUNT


@pytest.fixture(scope="module")
def sessions():
    """sessions.cpp from clang++ -g -O0."""
    return build()


@pytest.fixture(scope="module")
def partly_optimized():
    """partly_optimized.cpp from clang++ -g -O2 (empty DW_OP_pieces)."""
    if not support.have("clang++"):
        pytest.skip("clang++ not installed")
    return support.build("partly_optimized.cpp", "clang++", ("-g", "-O2"))


def build(compiler="clang++"):
    if not support.have(compiler):
        pytest.skip("%s not installed" % compiler)
    return support.build(SOURCE, compiler)


def gdbserver():
    for candidate in GDBSERVER_CANDIDATES:
        found = shutil.which(candidate)
        if found:
            return found
    pytest.skip("no gdbserver (apt-get install gdbserver, or GDB 18's venv)")


def kill_group(process):
    """SIGKILL ``process``'s own process group (started with start_new_session), then reap."""
    if process.poll() is None:
        try:
            os.killpg(process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    try:
        process.wait(timeout=30)
    except subprocess.TimeoutExpired:
        pass


@contextlib.contextmanager
def started(arguments, **options):
    """A process in its own session, killed with its group at the end."""
    process = subprocess.Popen(arguments, start_new_session=True, **options)
    # ``process.below``: pids to kill too (``remember_below``); a server's inferior runs in a
    # session of its own and outlives a server the debugger detached from
    process.below = []
    try:
        yield process
    finally:
        kill_pids(process.below + descendants(process.pid))
        kill_group(process)


def remember_below(process):
    """Note the processes ``process`` (from ``started``) has started so far, to kill them."""
    process.below.extend(descendants(process.pid))


def _line(process, timeout=60):
    deadline = time.monotonic() + timeout
    import select
    while time.monotonic() < deadline:
        ready, _, _ = select.select([process.stdout], [], [], 0.5)
        if ready:
            return process.stdout.readline()
        if process.poll() is not None:
            break
    raise AssertionError("no line from %s" % (process.args,))


@contextlib.contextmanager
def core_of_a_running_process(program, directory, size=4096):
    """(core path, process): a core written by gcore of the running program, which then
    changed every matrix (and keeps running until the context ends)."""
    gcore = shutil.which("gcore")
    if not gcore:
        pytest.skip("no gcore (apt-get install gdb)")
    with started([program, str(size)], stdout=subprocess.PIPE, text=True) as process:
        ready = _line(process)
        assert ready.startswith("ready "), ready
        pid = int(ready.split()[1])
        prefix = os.path.join(str(directory), "running")
        subprocess.run([gcore, "-o", prefix, str(pid)], capture_output=True, timeout=120,
                       check=True)
        core = "%s.%d" % (prefix, pid)
        assert os.path.exists(core)
        assert process.poll() is None, "gcore leaves the process running"
        os.kill(pid, signal.SIGUSR1)
        assert _line(process).strip() == "changed"
        yield core, process


def reader(lines):
    """The report's one line naming the reader."""
    found = [line for line in lines if line.startswith("reader: ")]
    assert len(found) == 1, "\n".join(lines)
    return found[0]


def free_port():
    """A TCP port on 127.0.0.1 that nothing listens on (for lldb-server, which honours the
    address; never for gdbserver, which listens on every interface)."""
    import socket
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def _parent(pid):
    try:
        with open("/proc/%d/stat" % pid, encoding="ascii", errors="replace") as stat:
            return int(stat.read().rsplit(")", 1)[1].split()[1])
    except (OSError, IndexError, ValueError):
        return None


def descendants(pid):
    """The pids of every process below ``pid``, children first."""
    parents = {}
    for name in os.listdir("/proc"):
        if name.isdigit():
            parents.setdefault(_parent(int(name)), []).append(int(name))
    found, queue = [], [pid]
    while queue:
        for child in parents.get(queue.pop(0), ()):
            found.append(child)
            queue.append(child)
    return found


def command_line(pid):
    try:
        with open("/proc/%d/cmdline" % pid, "rb") as handle:
            return handle.read().replace(b"\0", b" ").decode("utf-8", "replace")
    except OSError:
        return ""


def kill_pids(pids):
    for pid in pids:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def no_core_files():
    """For preexec_fn: no core file from this process or its children (a server that loses
    its debugger may abort)."""
    import resource
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def wait_listening(port, timeout=30):
    """Until something listens on 127.0.0.1:``port`` (read from /proc/net/tcp: a probing
    connection would be the one connection lldb-server gdbserver accepts)."""
    wanted = "0100007F:%04X" % port
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        with open("/proc/net/tcp", encoding="ascii") as table:
            if any(line.split()[1] == wanted and line.split()[3] == "0A"
                   for line in table.readlines()[1:]):
                return
        time.sleep(0.1)
    raise AssertionError("nothing listens on 127.0.0.1:%d" % port)


DECLARED_HINTS = {
    "g++": "<matrix: %s>" % readout.INCOMPLETE_DECLARED,
    "clang++": "<matrix: incomplete type: build with -fstandalone-debug>"}


@pytest.fixture(scope="module", params=sorted(DECLARED_HINTS))
def declared_only(request):
    """(declared_only.cpp built by g++ and by clang++, the marker its producer calls for)."""
    if not support.have(request.param):
        pytest.skip("%s not installed" % request.param)
    return support.build("declared_only.cpp", request.param), DECLARED_HINTS[request.param]
