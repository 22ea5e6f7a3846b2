"""LLDB's ``matrix scan`` and ``matrix diff``.

Command plumbing and a fast memory reader: debugger_common.walker finds where
the elements are (over providers.LldbTypes, never through the synthetic
children) and debugger_common.scan reads and takes them apart.
"""

import sys

import lldb


from debugger_common import commands, readout, scan, walker
from debugger_common.settings import SETTINGS

from . import locations, providers



def _falling_back(fast, slow):
    """The fast reader; where it fails, LLDB's own (which says why it cannot read)."""
    def read(address, size):
        try:
            return fast(address, size)
        except (OSError, ValueError, OverflowError):
            return slow(address, size)
    return read


SLOW_READER = "SBProcess.ReadMemory"


def _status(pid):
    """{field: value} of /proc/PID/status; {} when it cannot be read."""
    try:
        with open("/proc/%d/status" % pid, encoding="utf-8", errors="replace") as handle:
            return dict(line.rstrip("\n").split(":\t", 1) for line in handle if ":\t" in line)
    except (OSError, ValueError):
        return {}


_SERVERS = ("lldb-server", "debugserver")


def _our_server(pid):
    """Whether process ``pid`` is an lldb-server or debugserver that this process started
    (a wheel's lldb-server runs under ld-linux: its program is one of the first arguments)."""
    import os
    if int(_status(pid).get("PPid", "0") or 0) != os.getpid():
        return False
    try:
        with open("/proc/%d/cmdline" % pid, "rb") as handle:
            arguments = handle.read(4096).split(b"\0")[:2]
    except OSError:
        return False
    return any(os.path.basename(argument.decode("utf-8", "replace")).startswith(_SERVERS)
               for argument in arguments)


def _same_memory(process):
    """(True, why) when ``process`` is a live process that this LLDB debugs on this host, so
    that /proc/PID/mem holds the memory LLDB reads; else (False, why not).

    Not for a core file (its pid may belong to the very process it was written from, still
    running: other memory), a remote target (even one on this machine: the pid is the
    server's to interpret), nor a pid whose tracer is not an lldb-server or debugserver
    this process started.
    """
    plugin = process.GetPluginName() or ""
    if plugin != "gdb-remote":
        return False, "core file" if "core" in plugin else "%s process" % (plugin or "no")
    platform = process.GetTarget().GetPlatform()
    is_host = getattr(platform, "IsHost", None)  # LLDB 23; LLDB 16 has the name only
    if platform.GetName() != "host" or (is_host is not None and not is_host()):
        return False, "remote platform %s" % platform.GetName()
    if process.GetState() != lldb.eStateStopped:
        return False, "process not stopped"
    pid = process.GetProcessID()
    tracer = int(_status(pid).get("TracerPid", "0") or 0) if pid else 0
    if not tracer:
        return False, "remote target" if pid else "no pid"
    if not _our_server(tracer):
        return False, "remote target: pid %d is not traced by an lldb-server this LLDB " \
            "started" % pid
    return True, "live process %d on this host" % pid


def _fast_reader(process, address, size):
    """(a reader of /proc/PID/mem or None, the one line naming the reader used and why).

    LLDB 16's ReadMemory moves about 33 MB/s through lldb-server (measured here: 64 MB in
    1.9 s), more than the whole numpy scan takes.  /proc/PID/mem is used only where it is
    the same memory (``_same_memory``) and the first bytes of the container read the same
    both ways; everything else reads through ``SBProcess.ReadMemory``.
    """
    import os
    try:
        same, why = _same_memory(process)
    except (AttributeError, TypeError, ValueError) as error:
        same, why = False, readout.error_text(error)
    if not same:
        return None, "reader: %s (%s)" % (SLOW_READER, why)
    pid = process.GetProcessID()
    try:
        handle = os.open("/proc/%d/mem" % pid, os.O_RDONLY)
    except OSError as error:
        return None, "reader: %s (/proc/%d/mem: %s)" % (SLOW_READER, pid, error.strerror)

    def read(start, length):
        data = os.pread(handle, length, start)
        if len(data) != length:
            raise ValueError("short read at 0x%x" % start)
        return data
    sample = min(size, 4096)
    try:
        if sample and read(address, sample) != providers.LldbTypes(process).read(address, sample):
            os.close(handle)
            return None, "reader: %s (/proc/%d/mem reads other bytes)" % (SLOW_READER, pid)
    except (OSError, ValueError, OverflowError):
        pass  # the first bytes are unreadable both ways or one: the scan says so per element
    _open_handles.append(handle)
    return read, "reader: /proc/%d/mem (%s)" % (pid, why)


# (a crashed process is stopped at its signal, its memory still there)
_GONE = {lldb.eStateExited: "the process exited", lldb.eStateDetached: "detached",
         lldb.eStateInvalid: "no process", lldb.eStateUnloaded: "no process"}


def _lost(process, error):
    """LLDB's words when ``process`` is gone (a lost connection, an exited process), else None.

    LLDB 16 and 23 keep a process whose lldb-server died ``stopped``; only the failed read
    says so (``failed to send packet: 'x7ffff0000,4000'``, where unmapped memory gives
    ``memory read failed for 0x...``).
    """
    if not process.IsValid():
        return "no process"
    text = readout.error_text(error)
    if "failed to send packet" in text or "connection" in text.lower():
        return "lost connection to the process (%s)" % text
    state = process.GetState()
    if state not in _GONE:
        return None
    description = process.GetExitDescription() if state == lldb.eStateExited else None
    return description or _GONE[state]


_open_handles = []  # closed at the next scan


def _close_handles():
    import os
    while _open_handles:
        try:
            os.close(_open_handles.pop())
        except OSError:
            pass



def locate(value, count, process):
    """The walker.Container of ``value``; UsageError for anything that is no container."""
    value = value.GetNonSyntheticValue()
    if value.GetType().IsReferenceType():
        value = value.Dereference().GetNonSyntheticValue()
    address = value.GetLoadAddress()

    def own(offset, size):
        error = lldb.SBError()
        data = value.GetData().ReadRawData(error, offset, size)
        if not error.Success() or data is None:
            raise readout.Unreadable(error.GetCString() or "value not readable")
        if locations.missing(value, size, offset):  # empty DWARF pieces, shown as zeros
            raise readout.Unreadable("optimized out")
        return data
    return walker.locate(providers.LldbTypes(process), value.GetType(),
                         None if address == lldb.LLDB_INVALID_ADDRESS else address, own, count)


def _progress(done, total):
    sys.stderr.write("matrix scan: %d of %d elements...\n" % (done, total))
    sys.stderr.flush()


def scan_command(debugger, text, exe_ctx, evaluate):
    """``matrix scan ...``: the report's text (a marker line for a garbage container); with
    --json, its JSON Lines (a marker line where the scan cannot start)."""
    expression, options = scan.parse_scan_command(text)
    value = evaluate(exe_ctx, expression)
    lines = [] if options["json"] else None
    kind = "cannot-evaluate"
    try:
        if not value.IsValid() or not value.GetType().IsValid():
            raise commands.UsageError("cannot evaluate %s: %s" % (
                expression, providers.evaluation_error(value)))
        kind = "not-a-container"
        container = locate(value, options["count"], exe_ctx.GetProcess())
        kind = "not-a-matrix"
        matrix_type, offset, description = walker.element_matrix(
            providers.LldbTypes(exe_ctx.GetProcess()), container, options["field"])
        kind = "not-a-container"
        result = _scan(debugger, exe_ctx, container, matrix_type, offset, options, expression,
                       description, lines)
    except commands.UsageError as error:
        if lines is None:
            raise
        return scan.marker_line(expression, readout.marker(str(error)), kind)
    except scan.Garbage as error:
        text = readout.marker(str(error))
        return text if lines is None else scan.marker_line(expression, text, "not-a-container")
    except readout.Unreadable as error:
        text = str(error)
        return text if lines is None else \
            scan.marker_line(expression, text, readout.marker_kind(text))
    text = "\n".join(lines) if lines is not None else \
        scan.report(result, description, expression, SETTINGS.order)
    if result.interrupted:
        # LLDB drops an interrupted command's result ("... Interrupted."): what was scanned
        # goes straight to the debugger's output
        _write_output(debugger, text + "\n")
        return None
    return text


def _scan(debugger, exe_ctx, container, matrix_type, offset, options, expression, description,
          lines):
    """The Scan of ``container``'s elements; with ``lines`` (a list), --json's lines too."""
    interpreter = debugger.GetCommandInterpreter()
    interrupted = getattr(debugger, "InterruptRequested", None) or interpreter.WasInterrupted
    _close_handles()
    reader = "reader: the value's own bytes"
    if container.read_is_process and container.count > 0:
        fast, reader = _fast_reader(exe_ctx.GetProcess(), container.address,
                                    container.count * max(container.stride, 0))
        if fast is not None:
            container.read = _falling_back(fast, container.read)
        container.read = scan.watching(
            container.read, lambda error: _lost(exe_ctx.GetProcess(), error))
    json_lines = None if lines is None else \
        scan.JsonLines(lines.append, expression, description, [reader])
    result = scan.scan(matrix_type, container.read, container.address + offset,
                       container.count, container.stride, SETTINGS,
                       limit=options["limit"], listed=options["list"],
                       layout=options["layout"],
                       progress=_progress if json_lines is None else None,  # --json: its own
                       interrupted=interrupted,
                       on_chunk=None if json_lines is None else json_lines.chunk,
                       sample=options["sample"])
    if json_lines is not None:
        json_lines.finish(result, SETTINGS.order)
    result.notes.append(reader)
    return result


def _write_output(debugger, text):
    try:
        debugger.GetOutputFile().Write(text.encode("utf-8"))
        debugger.GetOutputFile().Flush()
    except Exception:  # older LLDB: the Python file object
        handle = debugger.GetOutputFileHandle()
        handle.write(text)
        handle.flush()


def diff_command(text, exe_ctx, evaluate):
    """``matrix diff A B``: the text (a marker line for a value that cannot be read)."""
    names = commands.parse_diff_command(text)
    results = []
    for name in names:
        value = evaluate(exe_ctx, name)
        if not value.IsValid() or not value.GetType().IsValid():
            raise commands.UsageError("cannot evaluate %s: %s" % (
                name, providers.evaluation_error(value)))
        value, matrix_type, followed = providers.matrix_value(value)
        if matrix_type is None:
            raise commands.UsageError(walker.NOT_A_MATRIX_VALUE % (
                "matrix diff", name, value.GetTypeName()))
        try:
            data = providers.read_matrix(value, matrix_type, followed)
        except readout.Unreadable as error:
            return "%s: %s" % (name, error)
        results.append(readout.diff_reading(matrix_type, data, SETTINGS))
    return readout.diff_text(results, names, SETTINGS)
