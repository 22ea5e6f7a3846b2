"""LLDB's ``matrix scan`` and ``matrix diff``.

Command plumbing and a fast memory reader: debugger_common.walker finds where
the elements are (over providers.LldbTypes, never through the synthetic
children) and debugger_common.scan reads and takes them apart.
"""

import sys

import lldb

from matrix_decompose import diff

from debugger_common import commands, readout, scan, walker
from debugger_common.settings import SETTINGS

from . import providers



def _falling_back(fast, slow):
    """The fast reader; where it fails, LLDB's own (which says why it cannot read)."""
    def read(address, size):
        try:
            return fast(address, size)
        except (OSError, ValueError, OverflowError):
            return slow(address, size)
    return read


def _fast_reader(process, address, size):
    """A reader of /proc/PID/mem for a live, stopped, local process, or None.

    LLDB 16's ReadMemory moves about 33 MB/s through lldb-server (measured here: 64 MB in
    1.9 s), more than the whole numpy scan takes.  Used only when the process is the
    target's own live one on this host (its executable is the target's) and the first
    bytes of the container read the same both ways; else None (core files, remote targets).
    """
    import os
    try:
        if process.GetState() != lldb.eStateStopped or \
                not process.GetTarget().GetPlatform().GetName() == "host":
            return None
        pid = process.GetProcessID()
        executable = process.GetTarget().GetExecutable()
        if not pid or os.path.realpath("/proc/%d/exe" % pid) != os.path.realpath(
                os.path.join(executable.GetDirectory() or "", executable.GetFilename() or "")):
            return None
        handle = os.open("/proc/%d/mem" % pid, os.O_RDONLY)
    except (OSError, AttributeError, TypeError):
        return None

    def read(start, length):
        data = os.pread(handle, length, start)
        if len(data) != length:
            raise ValueError("short read at 0x%x" % start)
        return data
    sample = min(size, 4096)
    try:
        if sample and read(address, sample) != providers.LldbTypes(process).read(address, sample):
            os.close(handle)
            return None
    except (OSError, ValueError, OverflowError):
        pass  # the first bytes are unreadable both ways or one: the scan says so per element
    _open_handles.append(handle)
    return read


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
        return data
    return walker.locate(providers.LldbTypes(process), value.GetType(),
                         None if address == lldb.LLDB_INVALID_ADDRESS else address, own, count)


def _progress(done, total):
    sys.stderr.write("matrix scan: %d of %d elements...\n" % (done, total))
    sys.stderr.flush()


def scan_command(debugger, text, exe_ctx, evaluate):
    """``matrix scan ...``: the report's text (a marker line for a garbage container)."""
    expression, options = scan.parse_scan_command(text)
    value = evaluate(exe_ctx, expression)
    if not value.IsValid() or not value.GetType().IsValid():
        raise commands.UsageError("cannot evaluate %s: %s" % (
            expression, value.GetError().GetCString()))
    try:
        container = locate(value, options["count"], exe_ctx.GetProcess())
    except readout.Unreadable as error:
        return str(error)
    matrix_type, offset, description = walker.element_matrix(providers.TYPES, container,
                                                             options["field"])
    interpreter = debugger.GetCommandInterpreter()
    interrupted = getattr(debugger, "InterruptRequested", None) or interpreter.WasInterrupted
    _close_handles()
    if container.read_is_process and container.count > 0:
        fast = _fast_reader(exe_ctx.GetProcess(), container.address,
                            container.count * max(container.stride, 0))
        if fast is not None:
            container.read = _falling_back(fast, container.read)
    try:
        result = scan.scan(matrix_type, container.read, container.address + offset,
                           container.count, container.stride, SETTINGS,
                           limit=options["limit"], listed=options["list"],
                           layout=options["layout"], progress=_progress,
                           interrupted=interrupted)
    except scan.Garbage as error:
        return readout.marker(str(error))
    text = scan.report(result, description, expression, SETTINGS.order)
    if result.interrupted:
        # LLDB drops an interrupted command's result ("... Interrupted."): what was scanned
        # goes straight to the debugger's output
        _write_output(debugger, text + "\n")
        return None
    return text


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
                name, value.GetError().GetCString()))
        value, matrix_type, followed = providers.matrix_value(value)
        if matrix_type is None:
            raise commands.UsageError(walker.NOT_A_MATRIX_VALUE % (
                "matrix diff", name, value.GetTypeName()))
        try:
            data = providers.read_matrix(value, matrix_type, followed)
        except readout.Unreadable as error:
            return "%s: %s" % (name, error)
        results.append(readout.decompose_data(matrix_type, data, SETTINGS, layout=(
            None if matrix_type.layout is not None else "column-major")))
    return diff.diff_report(results[0], results[1], names, SETTINGS.precision,
                            readout.ascii_output(SETTINGS), SETTINGS.order)
