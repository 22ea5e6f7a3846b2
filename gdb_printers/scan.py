"""GDB's ``matrix scan``, ``matrix diff`` and ``$matrix_count_nonfinite``.

Command plumbing only: debugger_common.walker finds where the elements are
(over printers.GdbTypes) and debugger_common.scan reads and takes them apart.
"""

import gdb


from debugger_common import commands, readout, scan, walker
from debugger_common.settings import SETTINGS

from . import printers

_REFERENCE_CODES = printers._REFERENCE_CODES


def _error(message):
    return gdb.GdbError(message)


def locate(value, count=None, command="matrix scan"):
    """The walker.Container of ``value``: an array, std::array, std::vector or a pointer
    (with ``count``).  GdbError for anything else."""
    if value.type.strip_typedefs().code in _REFERENCE_CODES:
        value = value.referenced_value()
    address = value.address  # None: a history value, a pointer an expression computed

    def own(offset, size):
        return printers.value_bytes(value, offset + size)[offset:]
    try:
        return walker.locate(printers.GDB_TYPES, value.type,
                             None if address is None else int(address), own, count, command)
    except commands.UsageError as error:
        raise _error(str(error)) from None


def element_matrix(container, field, command="matrix scan"):
    """(MatrixType, byte offset of the matrix in an element, description)."""
    try:
        return walker.element_matrix(printers.GDB_TYPES, container, field, command)
    except commands.UsageError as error:
        raise _error(str(error)) from None


def _progress(done, total):
    gdb.write("matrix scan: %d of %d elements...\n" % (done, total), gdb.STDERR)
    gdb.flush()


_TARGETS = {"native": "live process", "core": "core file", "remote": "remote target",
            "extended-remote": "remote target"}


def reader_line(read_is_process=True):
    """The report's line naming what the scan read: always GDB's own reading of the
    selected inferior (a core file's contents for a core, the server's for a remote),
    never /proc/PID/mem."""
    if not read_is_process:
        return "reader: the value's own bytes"
    connection = getattr(gdb.selected_inferior(), "connection", None)  # GDB 11 and later
    kind = getattr(connection, "type", None)
    what = _TARGETS.get(kind, kind or "no target")
    if kind != "native" and getattr(connection, "details", None):
        what += " %s" % connection.details
    return "reader: GDB's read_memory (%s)" % what


def _lost(error):
    """GDB's words when the session is gone (a closed connection, an exited process) after
    ``error``, else None."""
    text = str(error)
    inferior = gdb.selected_inferior()
    if not inferior.is_valid() or not inferior.pid:
        return text if "connection" in text.lower() or "remote" in text.lower() else \
            "no process (%s)" % text
    if getattr(getattr(inferior, "connection", None), "type", None) == "native":
        try:
            with open("/proc/%d/stat" % inferior.pid, encoding="ascii", errors="replace") as stat:
                state = stat.read().rsplit(")", 1)[1].split()[0]
        except (OSError, IndexError):
            state = "X"
        if state in ("Z", "X"):
            return "process %d exited" % inferior.pid
    return None


def _scan(expression, options):
    """(the scan's result, what was scanned) of ``matrix scan EXPR OPTIONS``."""
    container = locate(gdb.parse_and_eval(expression), options["count"])
    matrix_type, offset, description = element_matrix(container, options["field"])
    return _scan_elements(container, matrix_type, offset, options), description


def _scan_elements(container, matrix_type, offset, options, lines=None):
    """The Scan of the elements of ``container``; ``lines`` (scan.JsonLines) gets each chunk
    and then the summary."""
    if container.read_is_process:
        container.read = scan.watching(container.read, _lost)
    result = scan.scan(matrix_type, container.read, container.address + offset,
                       container.count, container.stride, SETTINGS, limit=options["limit"],
                       listed=options["list"], layout=options["layout"],
                       progress=_progress if lines is None else None,  # --json: its own
                       on_chunk=None if lines is None else lines.chunk,
                       sample=options["sample"])
    if lines is not None:
        lines.finish(result, SETTINGS.order)
    result.notes.append(reader_line(container.read_is_process))
    return result


def _write_line(line):
    gdb.write(line + "\n")
    gdb.flush()


def json_scan(expression, options):
    """``matrix scan EXPR --json``: JSON Lines, or one marker line saying why there are none."""
    kind = "cannot-evaluate"
    try:
        value = gdb.parse_and_eval(expression)
        kind = "not-a-container"
        container = locate(value, options["count"])
        kind = "not-a-matrix"
        matrix_type, offset, description = element_matrix(container, options["field"])
        kind = "error"
        lines = scan.JsonLines(_write_line, expression, description,
                               [reader_line(container.read_is_process)])
        _scan_elements(container, matrix_type, offset, options, lines)
    except scan.Garbage as error:
        _write_line(scan.marker_line(expression, readout.marker(str(error)), "not-a-container"))
    except readout.Unreadable as error:
        _write_line(scan.marker_line(expression, str(error), readout.marker_kind(str(error))))
    except Exception as error:  # gdb.error, GdbError: one line, never a traceback
        _write_line(scan.marker_line(expression, readout.marker(readout.error_text(error)),
                                     kind))


class ScanCommand(gdb.Command):
    """Scan an array or vector of matrices: counts per kind and flag, the first anomalies, ranges.

Usage: matrix scan EXPR [--field MEMBER] [--count N] [--list KIND] [--limit K] [--layout L]
                       [--json [--sample N]]
EXPR: a C array, std::array, std::vector (libstdc++ or libc++), *p@N, or a
pointer with --count N.  --field MEMBER scans the matrix member of each struct
element; --limit K shows the first K (default 5) of each anomaly; --list KIND
lists every element of a kind or flag (affine degenerate projective non-finite
unreadable perspective mirrored sheared non-uniform-scale gimbal-lock all);
--layout column-major|row-major reads plain float[16] arrays in that layout;
--json prints JSON Lines (a header, every element by chunks, a summary);
--sample N: the chunks give the parts of every k-th element (at most N) and of
every anomaly.
Uses numpy when the debugger's Python has it; Ctrl-C stops and keeps the counts."""

    def __init__(self):
        super().__init__("matrix scan", gdb.COMMAND_DATA, gdb.COMPLETE_EXPRESSION)

    def invoke(self, argument, from_tty):
        try:
            expression, options = scan.parse_scan_command(argument)
        except commands.UsageError as error:
            raise _error(str(error)) from None
        if options["json"]:
            json_scan(expression, options)
            return
        try:
            found = printers.read_or_say_why(_scan, expression, options)
        except scan.Garbage as error:
            gdb.write(readout.marker(str(error)) + "\n")
            return
        if found is not None:
            result, description = found
            gdb.write(scan.report(result, description, expression, SETTINGS.order) + "\n")


def _reading(name):
    """The reading of the matrix ``name`` evaluates to, for ``matrix diff``."""
    evaluated = gdb.parse_and_eval(name)
    value, matrix_type = printers.lookup_matrix(evaluated)
    if matrix_type is None:
        raise _error(walker.NOT_A_MATRIX_VALUE % ("matrix diff", name, evaluated.type))
    return readout.diff_reading(matrix_type, printers.matrix_bytes(value, matrix_type), SETTINGS)


class DiffCommand(gdb.Command):
    """The transform that takes matrix A to matrix B.

Usage: matrix diff EXPR_A EXPR_B
Shows B*A^-1 (the change in the parent's frame) and A^-1*B (in A's own frame)
as translation, rotation and scale, each rotation also as one angle about one
axis, and the largest element difference.  A and B: expressions or history
values ($1, $2), of any matrix types of the same shape."""

    def __init__(self):
        super().__init__("matrix diff", gdb.COMMAND_DATA, gdb.COMPLETE_EXPRESSION)

    def invoke(self, argument, from_tty):
        try:
            names = commands.parse_diff_command(argument)
        except commands.UsageError as error:
            raise _error(str(error)) from None
        results = []
        for name in names:
            try:
                result = printers.read_or_say_why(_reading, name, prefix=name + ": ")
            except ValueError as error:
                gdb.write("%s: %s\n" % (name, readout.marker(str(error))))
                return
            if result is None:
                return
            results.append(result)
        gdb.write(readout.diff_text(results, names, SETTINGS) + "\n")


class CountNonfinite(gdb.Function):
    """$matrix_count_nonfinite(EXPR[, N]): how many matrices of an array, std::array,
std::vector or pointer (N elements; N is needed for a pointer) hold NaN or infinity.
Unreadable elements count.  e.g. break skin_update if $matrix_count_nonfinite(bones, 128) > 0"""

    def __init__(self):
        super().__init__("matrix_count_nonfinite")

    def invoke(self, value, count=None):
        try:
            command = "$matrix_count_nonfinite"
            if count is None:
                value = _decayed_array(value) or value
            container = locate(value, None if count is None else int(count), command)
            matrix_type, offset, _ = element_matrix(container, None, command)
            read = scan.watching(container.read, _lost) if container.read_is_process else \
                container.read
            return scan.count_nonfinite(matrix_type, read, container.address + offset,
                                        container.count, container.stride)
        except (scan.Garbage, scan.Lost) as error:
            raise _error("$matrix_count_nonfinite: %s" % error) from None
        except (gdb.error, readout.Unreadable) as error:
            raise _error("$matrix_count_nonfinite: %s" % error) from None


def _decayed_array(value):
    """The C array GDB turned into ``value`` when it passed it to a function (a pointer that
    is no lvalue), found as the one array variable of the selected frame's blocks and of the
    program, of its element type, whose storage starts where it points; None otherwise."""
    kind = value.type.strip_typedefs()
    if kind.code != gdb.TYPE_CODE_PTR or value.address is not None:
        return None
    element = kind.target().strip_typedefs().unqualified()
    address = int(value)
    try:
        frame = gdb.selected_frame()
        block = frame.block()
    except (gdb.error, RuntimeError):
        frame, block = None, None
    found = []
    while block is not None:
        for symbol in block:
            if not (symbol.is_variable or symbol.is_argument):
                continue
            array = symbol.type.strip_typedefs()
            if array.code != gdb.TYPE_CODE_ARRAY or \
                    array.target().strip_typedefs().unqualified() != element:
                continue
            variable = symbol.value(frame) if symbol.needs_frame else symbol.value()
            if variable.address is not None and int(variable.address) == address:
                found.append(variable)
        block = block.superblock
    return found[0] if len(found) == 1 else None


def install():
    return [ScanCommand(), DiffCommand(), CountNonfinite()]
