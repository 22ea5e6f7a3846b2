"""Where a container's elements are and where a member sits, walked once for both debuggers.

``matrix scan`` takes a C array, a ``std::array``, a ``std::vector``
(libstdc++ or libc++: the begin and end pointers are read, never the
container printers) or a pointer with an element count; ``--field a.b``
picks a member of every element; a catalog type's members (a quaternion's
``x``, ``y``...) become byte offsets.  All three walk types here, and read
only the bytes they need (a pointer's value, a vector's two pointers).

Each adapter implements a small interface (``GdbTypes`` in
gdb_printers/printers.py, ``LldbTypes`` in lldb_formatters/providers.py);
every method sees through typedefs and cv-qualifiers:

- ``kind(t)``: "pointer", "array", "struct" (a class or union too) or None
- ``name(t)``: the type's name as the debugger prints it
- ``size(t)``: its size in bytes
- ``target(t)``: a pointer's target type, an array's element type
- ``fields(t)``: its non-static data members and direct base classes in
  declaration order, as ``(name, byte offset, type, is_base)``; an
  anonymous struct or union member has no name ("" or None)
- ``read(address, size)``: process memory, bytes; raises when it cannot
- ``byte_order``: "little" or "big"
- ``matrix_type(t)``: the catalog's MatrixType of ``t``, or None
- ``incomplete_message(t)``: the marker text for a catalog type ``t`` whose
  definition the debug info lacks (``readout.incomplete_message`` of the
  producers of the debug info it comes from)
- ``loaded_files()``: the paths of the files the process has loaded (its shared
  libraries: catalog.Declared.trusted)
"""

from __future__ import annotations

from . import catalog, scan
from .commands import UsageError
from .readout import Unreadable, check_declared, unreadable

TYPE_CHECKING = False  # typing for the type checker only: the debuggers never import it for us
if TYPE_CHECKING:
    from typing import Any, Callable, Optional, Sequence, Tuple, Union

    from .catalog import MatrixType
    from .scan import Buffer, Read

    # the adapter's GdbTypes or LldbTypes (the interface above): duck-typed, no common base
    Types = Any
    DebuggerType = Any  # a gdb.Type or an lldb.SBType: only the adapter's Types looks inside
    # a value's own bytes, ``own(offset, size)``, as the debugger holds them; raises
    # readout.Unreadable where they are not there
    Own = Callable[[int, int], Buffer]

NOT_A_CONTAINER = "%s: %s is no array, std::array, std::vector or pointer"
POINTER_NEEDS_COUNT = "%s: %s is a pointer: give the element count with --count N"
# a convenience function takes the count as its second argument
FUNCTION_POINTER_NEEDS_COUNT = ("%s: %s is a pointer: give the element count as the second "
                                "argument, %s(V, N)")
NO_MEMBER = "%s: %s has no member %s"
NOT_A_MATRIX = ("%s: %s is no matrix type (see `help matrix`, `matrix register`; "
                "--field MEMBER picks a member)")
NOT_IN_PLACE = ("%s: the numbers of %s are where its data pointer points, not in the "
                "element: print each one")
NOT_A_MATRIX_VALUE = "%s: %s is of type %s, which is no matrix type (see `help matrix`)"
NOT_SCANNED = ("%s: %s reads as a %s: matrix scan takes 4x4, 3x4 and 3x3 matrices apart; "
               "print the elements instead")
# what matrix scan calls each reading it does not take apart
_READING_NAMES = {catalog.QUATERNION: "quaternion", catalog.TRS: "translation, rotation and "
                  "scale", catalog.PLANAR: "2D transform", catalog.ROTATOR: "rotator",
                  catalog.DUAL_QUATERNION: "dual quaternion", catalog.RIGID: "pose",
                  catalog.AXIS_ANGLE: "rotation about an axis",
                  catalog.SINE_COSINE: "2D rotation"}


class NoMember(LookupError):
    """``owner`` (a type) has no member ``name``."""

    def __init__(self, owner: DebuggerType, name: str) -> None:
        super().__init__(name)
        self.owner, self.name = owner, name


def member(types: Types, struct_type: DebuggerType, name: str
           ) -> Optional[Tuple[int, DebuggerType]]:
    """(byte offset, type) of the member ``name`` of ``struct_type``, or None.

    A class's own members and those of its anonymous structs and unions
    (which C++ counts as its own) come before its base classes' members,
    so a member hides a base's member of the same name.
    """
    bases = []
    for field_name, offset, field_type, is_base in types.fields(struct_type):
        if is_base:
            bases.append((offset, field_type))
        elif field_name == name:
            return offset, field_type
        elif not field_name:
            found = member(types, field_type, name)
            if found is not None:
                return offset + found[0], found[1]
    for offset, base in bases:
        found = member(types, base, name)
        if found is not None:
            return offset + found[0], found[1]
    return None


def member_path(types: Types, root: DebuggerType, names: Union[str, Sequence[str]]
                ) -> Tuple[int, DebuggerType]:
    """(byte offset from the start of ``root``, type) of the member ``names`` ("pose.world"
    or a sequence of names); NoMember names the first one missing."""
    offset, current = 0, root
    for name in names.split(".") if isinstance(names, str) else names:
        found = member(types, current, name)
        if found is None:
            raise NoMember(current, name)
        offset += found[0]
        current = found[1]
    return offset, current


def member_offset(types: Types, root: DebuggerType, path: str) -> Optional[int]:
    """Byte offset of the member ``path`` ("a.b") from the start of ``root``, or None."""
    try:
        return member_path(types, root, path)[0]
    except NoMember:
        return None


class Container:
    """Where the elements are: ``address``, ``count``, ``stride``, ``element_type``, and
    ``read(address, size)``: process memory, or (``read_is_process`` False) a value's own
    bytes."""

    def __init__(self, address: int, count: int, element_type: DebuggerType, stride: int,
                 read: Read, read_is_process: bool = True, byte_span: Optional[int] = None,
                 asked: Optional[int] = None) -> None:
        self.address, self.count, self.element_type = address, count, element_type
        self.stride = stride
        self.read, self.read_is_process = read, read_is_process
        # a std::vector's bytes from begin to end, and the count asked for: an element
        # type of size 0 in the debug info has its count worked out again (sized_by)
        self.byte_span, self.asked = byte_span, asked

    def sized_by(self, stride: int) -> None:
        """Take ``stride`` as the element size (a type the debug info has by name only)."""
        self.stride = stride
        if self.byte_span is not None:
            total = self.byte_span // stride
            self.count = total if self.asked is None or not 0 <= self.asked < total else \
                self.asked


def locate(types: Types, value_type: DebuggerType, address: Optional[int],
           own: Optional[Own] = None, count: Optional[int] = None, command: str = "matrix scan"
           ) -> Container:
    """The Container of a value of ``value_type`` at ``address`` (None: not in memory).

    ``own(offset, size)``, when given, returns the value's own bytes as the
    debugger holds them; a pointer's value is read there (a computed
    pointer may have an address that does not hold it), an array's elements
    only when it is not in memory.  ``count``: how many elements to take
    (needed for a pointer; at most the container's size otherwise).
    UsageError for anything that is no container, readout.Unreadable for a
    pointer that cannot be read.
    """
    kind = types.kind(value_type)
    if kind == "pointer":
        if count is None:
            if command.startswith("$"):
                raise UsageError(FUNCTION_POINTER_NEEDS_COUNT % (
                    command, types.name(value_type), command))
            raise UsageError(POINTER_NEEDS_COUNT % (command, types.name(value_type)))
        element = types.target(value_type)
        return Container(_pointer_at(types, value_type, address, own, 0), count, element,
                         types.size(element), types.read)
    if kind == "array":
        element = types.target(value_type)
        stride = types.size(element)
        total = types.size(value_type) // max(stride, 1)
        if count is not None:
            total = min(count, total)
        if address is None:
            # not in memory: the adapters then give its own bytes
            base, read = scan.reader_over(own(0, types.size(value_type)))  # type: ignore[misc]
            return Container(base, total, element, stride, read, read_is_process=False)
        return Container(address, total, element, stride, types.read)
    if kind == "struct":
        found = _vector(types, value_type, address, own, count)
        if found is not None:
            return found
        for name in scan.ARRAY_MEMBERS:
            elements = member(types, value_type, name)
            if elements is not None and types.kind(elements[1]) == "array":
                offset = elements[0]
                return locate(types, elements[1], None if address is None else address + offset,
                              _shifted(own, offset), count, command)
    raise UsageError(NOT_A_CONTAINER % (command, types.name(value_type)))


def _shifted(own, by):
    if own is None:
        return None
    return lambda offset, size: own(by + offset, size)


def _vector(types, vector_type, address, own, count):
    """The Container of a std::vector of either standard library, or None."""
    for begin_path, end_path in scan.VECTOR_MEMBERS:
        try:
            begin_offset, pointer_type = member_path(types, vector_type, begin_path)
            end_offset, _ = member_path(types, vector_type, end_path)
        except NoMember:
            continue
        if types.kind(pointer_type) != "pointer":
            continue
        element = types.target(pointer_type)
        stride = types.size(element)
        begin = _pointer_at(types, pointer_type, address, own, begin_offset)
        end = _pointer_at(types, pointer_type, address, own, end_offset)
        total = (end - begin) // max(stride, 1)  # negative when begin > end: scan says so
        if count is not None and 0 <= count < total:
            total = count
        return Container(begin, total, element, stride, types.read, byte_span=end - begin,
                         asked=count)
    return None


def _pointer_at(types, pointer_type, address, own, offset):
    """The address a pointer ``offset`` bytes into a value holds."""
    size = types.size(pointer_type)
    if own is not None:
        data = own(offset, size)
    else:
        try:
            data = types.read(address + offset, size)
        except Exception:  # each debugger raises its own error for unmapped memory
            data = None
    if data is None or len(data) < size:
        raise unreadable(size, address + offset) if address is not None else \
            Unreadable("value not readable")
    return int.from_bytes(bytes(data[:size]), types.byte_order)


def element_matrix(types: Types, container: Container, field: Optional[str],
                   command: str = "matrix scan") -> Tuple[MatrixType, int, str]:
    """(MatrixType, byte offset of the matrix in an element, description) of the
    elements, or of their member ``field`` ("local", "pose.world"); UsageError when
    that member is missing or no matrix, readout.Unreadable (the incomplete-type
    marker) when it is a catalog type the debug info only declares."""
    element = container.element_type
    offset, matrix_place = 0, element
    if field:
        try:
            offset, matrix_place = member_path(types, element, field)
        except NoMember as missing:
            raise UsageError(NO_MEMBER % (command, types.name(missing.owner), missing.name)) \
                from None
    matrix_type = types.matrix_type(matrix_place)
    if matrix_type is not None and matrix_type.kind == catalog.INCOMPLETE:
        # its size is 0: say what print says, not "element size 0"
        raise Unreadable(types.incomplete_message(matrix_place))
    if matrix_type is not None and matrix_type.declared is not None:
        # by name only in the debug info: the catalog's layout, and its size the stride
        check_declared(matrix_type, types.loaded_files,
                       lambda: types.incomplete_message(matrix_place))
        if not field:
            container.sized_by(matrix_type.declared.size)
    if matrix_type is None:
        what = "member %s of %s" % (field, types.name(element)) if field else \
            "element type %s" % types.name(element)
        raise UsageError(NOT_A_MATRIX % (command, what))
    if matrix_type.kind == catalog.DYNAMIC or matrix_type.pointer is not None:
        raise UsageError(NOT_IN_PLACE % (command, types.name(matrix_place)))
    if command == "matrix scan" and matrix_type.kind != catalog.MATRIX:
        what = "member %s of %s" % (field, types.name(element)) if field else \
            "element type %s" % types.name(element)
        raise UsageError(NOT_SCANNED % (command, what, _READING_NAMES.get(
            matrix_type.kind, matrix_type.kind)))
    name = types.name(element) if field else types.name(matrix_place)
    return matrix_type, offset, scan.describe(name, field, matrix_type)
