"""GDB's ``matrix scan``, ``matrix diff`` and ``$matrix_count_nonfinite``.

Only where the elements are is found here -- a C array, ``std::array``,
``std::vector`` (libstdc++'s ``_M_start``/``_M_finish`` or libc++'s
``__begin_``/``__end_``, read directly), a pointer with ``--count N``,
``*p@N`` -- and memory is read in chunks; the core does the rest.
"""

import gdb

from matrix_decompose import diff

from debugger_common import commands, readout, scan
from debugger_common.settings import SETTINGS

from . import printers

_REFERENCE_CODES = printers._REFERENCE_CODES


def _error(message):
    return gdb.GdbError(message)


def _member(value, path):
    for name in path:
        value = value[name]
    return value


class Container:
    """Where the elements are: ``address``, ``count``, ``stride``, the element type,
    and ``read(address, size)`` (process memory, or a value's own bytes)."""

    def __init__(self, address, count, element_type, read=None):
        self.address, self.count, self.element_type = address, count, element_type
        self.stride = element_type.sizeof
        self.read = read or _read_memory


def _read_memory(address, size):
    return memoryview(gdb.selected_inferior().read_memory(address, size))  # no copy



def locate(value, count=None):
    """The Container of ``value``: an array, std::array, std::vector or a pointer (with
    ``count``).  GdbError for anything else."""
    value_type = value.type.strip_typedefs()
    if value_type.code in _REFERENCE_CODES:
        value = value.referenced_value()
        value_type = value.type.strip_typedefs()
    if value_type.code == gdb.TYPE_CODE_PTR:
        if count is None:
            raise _error("matrix scan: %s is a pointer: give the element count with --count N"
                         % value.type)
        return Container(int(value), count, value_type.target())
    if value_type.code == gdb.TYPE_CODE_ARRAY:
        element = value_type.target()
        total = value_type.sizeof // max(element.sizeof, 1)
        if value.address is not None:
            address, read = int(value.address), None
        else:
            address, read = scan.reader_over(printers.value_bytes(value, value_type.sizeof))
        return Container(address, total if count is None else min(count, total), element, read)
    if value_type.code == gdb.TYPE_CODE_STRUCT:
        for begin_path, end_path in scan.VECTOR_MEMBERS:
            try:
                begin, end = _member(value, begin_path), _member(value, end_path)
            except gdb.error:
                continue
            if begin.type.strip_typedefs().code != gdb.TYPE_CODE_PTR:
                continue
            element = begin.type.strip_typedefs().target()
            size = max(element.sizeof, 1)
            difference = int(end) - int(begin)
            total = difference // size  # negative when begin > end
            if count is not None and 0 <= count < total:
                total = count
            return Container(int(begin), total, element)
        for name in scan.ARRAY_MEMBERS:
            try:
                return locate(value[name], count)
            except gdb.error:
                continue
    raise _error("matrix scan: %s is no array, std::array, std::vector or pointer"
                 % value.type)


def _field(element_type, path):
    """(byte offset, field type) of the member ``path`` ("local" or "pose.world")."""
    offset, current = 0, element_type
    for name in path.split("."):
        found = _find_field(current.strip_typedefs(), name)
        if found is None:
            raise _error("matrix scan: %s has no member %s" % (current, name))
        field_offset, current = found
        offset += field_offset
    return offset, current


def _find_field(struct_type, name):
    if struct_type.code not in (gdb.TYPE_CODE_STRUCT, gdb.TYPE_CODE_UNION):
        return None
    for field in struct_type.fields():
        if field.name == name and not field.is_base_class:
            return field.bitpos // 8, field.type
    for field in struct_type.fields():  # members inherited from a base
        if field.is_base_class:
            found = _find_field(field.type.strip_typedefs(), name)
            if found is not None:
                return field.bitpos // 8 + found[0], found[1]
    return None


def element_matrix(container, field):
    """(MatrixType, byte offset of the matrix in an element, description)."""
    offset, matrix_gdb_type = (0, container.element_type) if not field else \
        _field(container.element_type, field)
    matrix_type = printers._classify(matrix_gdb_type)
    if matrix_type is None:
        what = "member %s of %s" % (field, container.element_type) if field else \
            "element type %s" % container.element_type
        raise _error("matrix scan: %s is no matrix type (see `help matrix`, `matrix register`; "
                     "--field MEMBER picks a member)" % what)
    name = str(matrix_gdb_type) if not field else str(container.element_type)
    return matrix_type, offset, scan.describe(name, field, matrix_type)


def _progress(done, total):
    gdb.write("matrix scan: %d of %d elements...\n" % (done, total), gdb.STDERR)
    gdb.flush()


def _scan(expression, options):
    """(the scan's result, what was scanned) of ``matrix scan EXPR OPTIONS``."""
    container = locate(gdb.parse_and_eval(expression), options["count"])
    matrix_type, offset, description = element_matrix(container, options["field"])
    return scan.scan(matrix_type, container.read, container.address + offset, container.count,
                     container.stride, SETTINGS, limit=options["limit"], listed=options["list"],
                     layout=options["layout"], progress=_progress), description


class ScanCommand(gdb.Command):
    """Scan an array or vector of matrices: counts per kind and flag, the first anomalies, ranges.

Usage: matrix scan EXPR [--field MEMBER] [--count N] [--list KIND] [--limit K]
EXPR: a C array, std::array, std::vector (libstdc++ or libc++), *p@N, or a
pointer with --count N.  --field MEMBER scans the matrix member of each struct
element; --limit K shows the first K (default 5) of each anomaly; --list KIND
lists every element of a kind or flag (affine degenerate projective non-finite
unreadable perspective mirrored sheared non-uniform-scale gimbal-lock all);
--layout column-major|row-major reads plain float[16] arrays in that layout.
Uses numpy when the debugger's Python has it; Ctrl-C stops and keeps the counts."""

    def __init__(self):
        super().__init__("matrix scan", gdb.COMMAND_DATA, gdb.COMPLETE_EXPRESSION)

    def invoke(self, argument, from_tty):
        try:
            expression, options = scan.parse_scan_command(argument)
        except commands.UsageError as error:
            raise _error(str(error)) from None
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
    value, matrix_type = printers.lookup_matrix(gdb.parse_and_eval(name))
    if matrix_type is None:
        raise _error("matrix diff: %s is no matrix type (see `help matrix`)" % name)
    data = printers.matrix_bytes(value, matrix_type)
    return readout.decompose_data(matrix_type, data, SETTINGS, layout=(
        None if matrix_type.layout is not None else "column-major"))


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
        gdb.write(diff.diff_report(results[0], results[1], names, SETTINGS.precision,
                                   readout.ascii_output(SETTINGS), SETTINGS.order,
                                   SETTINGS.angles) + "\n")


class CountNonfinite(gdb.Function):
    """$matrix_count_nonfinite(EXPR[, N]): how many matrices of an array, std::array,
std::vector or pointer (N elements; N is needed for a pointer) hold NaN or infinity.
Unreadable elements count.  e.g. break skin_update if $matrix_count_nonfinite(bones, 128) > 0"""

    def __init__(self):
        super().__init__("matrix_count_nonfinite")

    def invoke(self, value, count=None):
        try:
            container = locate(value, None if count is None else int(count))
            matrix_type, offset, _ = element_matrix(container, None)
            return scan.count_nonfinite(matrix_type, container.read, container.address + offset,
                                        container.count, container.stride)
        except scan.Garbage as error:
            raise _error("$matrix_count_nonfinite: %s" % error) from None
        except gdb.GdbError as error:
            raise _error(str(error).replace("matrix scan:", "$matrix_count_nonfinite:")) \
                from None
        except (gdb.error, readout.Unreadable) as error:
            raise _error("$matrix_count_nonfinite: %s" % error) from None


def install():
    return [ScanCommand(), DiffCommand(), CountNonfinite()]
