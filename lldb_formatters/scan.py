"""LLDB's ``matrix scan`` and ``matrix diff``.

Only where the elements are is found here -- a C array, ``std::array``,
``std::vector`` (libstdc++'s ``_M_start``/``_M_finish`` or libc++'s
``__begin_``/``__end_``, read directly, never through the synthetic
children), a pointer with ``--count N`` -- and memory is read in chunks with
``SBProcess.ReadMemory``; the core does the rest.
"""

import sys

import lldb

from matrix_decompose import diff

from debugger_common import commands, readout, scan
from debugger_common.settings import SETTINGS

from . import providers



def _member(value, path):
    for name in path:
        value = value.GetChildMemberWithName(name)
        if not value.IsValid():
            return None
    return value


class Container:
    def __init__(self, address, count, element_type, read, read_is_process=True):
        self.address, self.count, self.element_type = address, count, element_type
        self.stride = element_type.GetByteSize()
        self.read = read
        self.read_is_process = read_is_process


def _falling_back(fast, slow):
    """The fast reader; where it fails, LLDB's own (which says why it cannot read)."""
    def read(address, size):
        try:
            return fast(address, size)
        except (OSError, ValueError, OverflowError):
            return slow(address, size)
    return read


def _process_reader(process):
    def read(address, size):
        error = lldb.SBError()
        data = process.ReadMemory(address, size, error)
        if not error.Success() or data is None:
            raise ValueError(error.GetCString() or "cannot read")
        return data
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
        if sample and read(address, sample) != _process_reader(process)(address, sample):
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
    """The Container of ``value``; UsageError for anything that is no container."""
    value = value.GetNonSyntheticValue()
    if value.GetType().IsReferenceType():
        value = value.Dereference().GetNonSyntheticValue()
    sbtype = value.GetType().GetCanonicalType()
    read = _process_reader(process)
    if sbtype.IsPointerType():
        if count is None:
            raise commands.UsageError("matrix scan: %s is a pointer: give the element count with "
                                     "--count N" % value.GetTypeName())
        return Container(value.GetValueAsUnsigned(), count, sbtype.GetPointeeType(), read)
    if sbtype.IsArrayType():
        element = sbtype.GetArrayElementType()
        total = sbtype.GetByteSize() // max(element.GetByteSize(), 1)
        address = value.GetLoadAddress()
        if address == lldb.LLDB_INVALID_ADDRESS:
            error = lldb.SBError()
            data = value.GetData().ReadRawData(error, 0, sbtype.GetByteSize())
            if not error.Success():
                raise commands.UsageError("matrix scan: %s" % error.GetCString())
            address, read = scan.reader_over(data)
            return Container(address, total if count is None else min(count, total), element,
                             read, read_is_process=False)
        return Container(address, total if count is None else min(count, total), element, read)
    for begin_path, end_path in scan.VECTOR_MEMBERS:
        begin, end = _member(value, begin_path), _member(value, end_path)
        if begin is None or end is None or not begin.GetType().GetCanonicalType().IsPointerType():
            continue
        element = begin.GetType().GetCanonicalType().GetPointeeType()
        size = max(element.GetByteSize(), 1)
        total = (end.GetValueAsUnsigned() - begin.GetValueAsUnsigned()) // size  # < 0: begin > end
        if count is not None and 0 <= count < total:
            total = count
        return Container(begin.GetValueAsUnsigned(), total, element, read)
    for name in scan.ARRAY_MEMBERS:
        member = value.GetChildMemberWithName(name)
        if member.IsValid():
            return locate(member, count, process)
    raise commands.UsageError("matrix scan: %s is no array, std::array, std::vector or pointer"
                             % value.GetTypeName())


def element_matrix(container, field):
    """(MatrixType, byte offset of the matrix in an element, description)."""
    offset, matrix_sbtype = 0, container.element_type
    if field:
        for name in field.split("."):
            found = providers._field(matrix_sbtype, name)
            if found is None:
                raise commands.UsageError("matrix scan: %s has no member %s" % (
                    matrix_sbtype.GetName(), name))
            offset += found[0]
            matrix_sbtype = found[1]
    matrix_type = providers.matrix_type_of(matrix_sbtype)
    if matrix_type is None:
        what = "member %s of %s" % (field, container.element_type.GetName()) if field else \
            "element type %s" % container.element_type.GetName()
        raise commands.UsageError("matrix scan: %s is no matrix type (see matrix register; "
                                 "--field MEMBER picks a member)" % what)
    name = container.element_type.GetName() if field else matrix_sbtype.GetName()
    return matrix_type, offset, scan.describe(name, field, matrix_type)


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
    container = locate(value, options["count"], exe_ctx.GetProcess())
    matrix_type, offset, description = element_matrix(container, options["field"])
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
            raise commands.UsageError("matrix diff: %s is of type %s, which is not a matrix type"
                                     % (name, value.GetTypeName()))
        try:
            data = providers.read_matrix(value, matrix_type, followed)
        except readout.Unreadable as error:
            return "%s: %s" % (name, error)
        results.append(readout.decompose_data(matrix_type, data, SETTINGS, layout=(
            None if matrix_type.layout is not None else "column-major")))
    return diff.diff_report(results[0], results[1], names, SETTINGS.precision,
                            readout.ascii_output(SETTINGS), SETTINGS.order, SETTINGS.angles)
