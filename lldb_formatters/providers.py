"""The summary function and synthetic children provider LLDB calls for each matrix value.

Each finds the value's type and bytes -- the non-synthetic value, one
``GetData()`` read, never an expression -- and asks debugger_common for the text
and the parts.  Like LLDB's own libcxx.py providers, they return None, 0 or a
``<matrix: ...>`` marker on garbage instead of raising: a traceback would
reach the user's terminal, or lldb-dap's stderr output.
"""

import inspect
import struct

import lldb

from debugger_common import catalog, readout, structure, walker
from debugger_common.settings import SETTINGS

from . import locations, producers

_SCALAR_OF_BASIC_TYPE = {lldb.eBasicTypeFloat: "float", lldb.eBasicTypeDouble: "double"}
_BASIC_TYPE_OF_SCALAR = {"float": lldb.eBasicTypeFloat, "double": lldb.eBasicTypeDouble}


def array_matrix_type(sbtype):
    """The MatrixType of a float or double array of one of catalog.ARRAY_SHAPES, or None."""
    dimensions = []
    while sbtype.IsArrayType():
        element = sbtype.GetArrayElementType()
        element_size = element.GetByteSize()
        if not element_size:
            return None
        dimensions.append(sbtype.GetByteSize() // element_size)
        sbtype = element.GetCanonicalType()
    scalar = _SCALAR_OF_BASIC_TYPE.get(sbtype.GetBasicType())
    if scalar is None:
        return None
    return catalog.array_type(scalar, tuple(dimensions))


def matrix_type_of(sbtype):
    """The MatrixType of an LLDB type (cv-qualifiers and typedefs see through), or None.

    A catalog type whose body the debug info lacks (clang's default
    -fno-standalone-debug drops some library classes) is read by the catalog's layout
    where its library fixes it (catalog.declared), else gets the kind ``incomplete``: its
    summary says so instead of reading garbage.
    """
    unqualified = sbtype.GetUnqualifiedType()
    canonical = unqualified.GetCanonicalType()
    found = _canonical_matrix_type(canonical)
    # a typedef's own name first (GetUnqualifiedType() strips a typedef of an array)
    typedef = sbtype if sbtype.IsTypedefType() else unqualified if \
        unqualified.IsTypedefType() else None
    if typedef is not None:
        named = catalog.classify_typedef(typedef.GetName(), canonical.GetByteSize(), found)
        if named is not None:
            found = named
    if found is not None and found.members is not None:
        found = catalog.resolve(found, lambda path: walker.member_offset(TYPES, canonical, path))
        if found is None and canonical.GetTypeClass() & _STRUCT_CLASSES:
            # a catalog name whose members this type lacks is another type of that name (a
            # `Matrix` that is not raylib's): its structure may still say what it is
            found = structure.classify(TYPES, canonical, canonical.GetName())
    if found is not None and isinstance(found.pointer, str):
        # read the pointer from the value's own bytes: its member's byte offset
        offset = walker.member_offset(TYPES, canonical, found.pointer)
        found = found._replace(pointer=offset) if offset is not None else None
    return found


def _canonical_matrix_type(canonical):
    """The MatrixType of a canonical type (members still named), or None."""
    if canonical.IsArrayType():
        return array_matrix_type(canonical)
    size = canonical.GetByteSize()
    if not size or not canonical.IsTypeComplete():
        return catalog.declared(canonical.GetName())
    found = catalog.classify(canonical.GetName(), size)
    if found is None and canonical.GetTypeClass() & _STRUCT_CLASSES:
        return structure.classify(TYPES, canonical, canonical.GetName())
    return found


_STRUCT_CLASSES = lldb.eTypeClassStruct | lldb.eTypeClassClass | lldb.eTypeClassUnion


class LldbTypes:
    """LLDB's side of debugger_common.walker's interface: types, ``process``'s memory (None:
    types only), the catalog."""

    def __init__(self, process=None):
        self.process = process

    def kind(self, sbtype):
        canonical = sbtype.GetCanonicalType()
        if canonical.IsPointerType():
            return "pointer"
        if canonical.IsArrayType() or canonical.IsVectorType():
            return "array"
        return "struct" if canonical.GetTypeClass() & _STRUCT_CLASSES else None

    def scalar(self, sbtype):
        canonical = sbtype.GetCanonicalType()
        basic = canonical.GetBasicType()
        if basic == lldb.eBasicTypeInvalid:
            return "integer" if canonical.GetTypeClass() & lldb.eTypeClassEnumeration else None
        return _SCALAR_OF_BASIC_TYPE.get(basic, "other")

    def name(self, sbtype):
        return sbtype.GetName()

    def size(self, sbtype):
        return sbtype.GetByteSize()

    def target(self, sbtype):
        # the type's own pointee or element keeps its typedef's name (ODE's dMatrix3 *, a
        # dMatrix3[4]), which the catalog may read; the canonical type's has lost it, and so
        # has the unqualified type's (LLDB 16: dMatrix3 * -> dReal[12])
        if sbtype.IsPointerType():
            return sbtype.GetPointeeType()
        if sbtype.IsArrayType():
            return sbtype.GetArrayElementType()
        canonical = sbtype.GetCanonicalType()
        if canonical.IsPointerType():
            return canonical.GetPointeeType()
        if canonical.IsVectorType():
            return canonical.GetVectorElementType()
        return canonical.GetArrayElementType()

    def fields(self, sbtype):
        canonical = sbtype.GetCanonicalType()
        found = []
        for index in range(canonical.GetNumberOfFields()):
            field = canonical.GetFieldAtIndex(index)
            found.append((field.GetName(), field.GetOffsetInBytes(), field.GetType(), False))
        for index in range(canonical.GetNumberOfDirectBaseClasses()):
            base = canonical.GetDirectBaseClassAtIndex(index)
            found.append((None, base.GetOffsetInBytes(), base.GetType(), True))
        return found

    def read(self, address, size):
        error = lldb.SBError()
        data = self.process.ReadMemory(address, size, error)
        if not error.Success() or data is None:
            raise ValueError(error.GetCString() or "cannot read")
        return data

    @property
    def byte_order(self):
        return "big" if self.process.GetByteOrder() == lldb.eByteOrderBig else "little"

    def matrix_type(self, sbtype):
        return matrix_type_of(sbtype)

    def incomplete_message(self, sbtype):
        return producers.incomplete_message(self.process)

    def loaded_files(self):
        return loaded_files(self.process.GetTarget())


TYPES = LldbTypes()


# (type name, byte size) -> (MatrixType or None, reached through a pointer or reference):
# LLDB calls a summary once per element of a 10 000-element vector, and one
# GetTypeName() is far cheaper than walking the SBType each time.  Emptied by the
# catalog whenever a registration may make a name a matrix.
_by_type_name = catalog.REGISTRATIONS.cache()


def _classify_value(value):
    sbtype = value.GetType()
    if sbtype.IsPointerType():
        return matrix_type_of(sbtype.GetPointeeType()), True
    if sbtype.IsReferenceType():
        return matrix_type_of(sbtype.GetDereferencedType()), True
    return matrix_type_of(sbtype), False


# `matrix disable FAMILY`: the families whose values the summaries and children leave as
# LLDB shows them (LLDB has one category, so no `type category disable matrix;glm`); the
# `matrix` command and `matrix scan` read them all the same, as in GDB
disabled_families = set()


def shown_matrix_value(valobj):
    """matrix_value, with no MatrixType for a value of a disabled family."""
    value, matrix_type, followed = matrix_value(valobj)
    if matrix_type is not None and matrix_type.family in disabled_families:
        return value, None, followed
    return value, matrix_type, followed


def matrix_value(valobj):
    """(the non-synthetic matrix value, its MatrixType, the pointer or reference followed or None)."""
    value = valobj.GetNonSyntheticValue()
    key = (value.GetTypeName(), value.GetByteSize())
    known = _by_type_name.get(key)
    if known is None:
        known = _by_type_name[key] = _classify_value(value)
    matrix_type, through = known
    if through and matrix_type is not None:
        return value.Dereference(), matrix_type, value
    return value, matrix_type, None


_NO_NUMBERS = (catalog.INCOMPLETE, catalog.UNRESOLVED)


def read_matrix(value, matrix_type, followed=None):
    """The bytes the matrix needs from the start of ``value``; readout.Unreadable says why not.

    ``followed``: the pointer or reference ``value`` was reached through,
    whose value is the address to name when the memory cannot be read.
    """
    if matrix_type.kind in _NO_NUMBERS:
        incomplete = producers.incomplete_message(
            followed if followed is not None else value  # (*pointer to it is no value)
        ) if matrix_type.kind == catalog.INCOMPLETE else None
        raise readout.Unreadable(readout.kind_problem(
            matrix_type, value.GetType().GetUnqualifiedType().GetCanonicalType().GetName(),
            incomplete))
    if matrix_type.kind == catalog.DYNAMIC:
        return _runtime_bytes(value, matrix_type)
    if matrix_type.declared is not None:
        return _declared_bytes(value, matrix_type, followed)
    needed = readout.bytes_needed(matrix_type)
    if matrix_type.pointer is not None:  # the scalars live where a member points (Eigen::Map)
        return _read_pointed(value, matrix_type.pointer, needed)
    size = value.GetByteSize()
    problem = size and readout.size_problem(size, matrix_type)
    if problem:  # a type too small for the registration
        raise readout.Unreadable(problem)
    # a dereferenced null pointer has data (zeros) and an error: look at the error
    if followed is None or value.GetError().Success():
        error = lldb.SBError()
        raw = value.GetData().ReadRawData(error, 0, needed)
        if raw is not None and error.Success() and len(raw) >= needed:
            if locations.missing(value, needed):  # LLDB shows missing DWARF pieces as zeros
                raise readout.Unreadable("optimized out")
            return raw
    error = value.GetError()
    address = followed.GetValueAsUnsigned() if followed is not None else value.GetLoadAddress()
    if address == lldb.LLDB_INVALID_ADDRESS:  # optimized out, in registers, ...
        raise readout.Unreadable(error.GetCString() or "value not available")
    raise readout.unreadable(needed, address)


def _declared_bytes(value, matrix_type, followed):
    """The bytes of a value whose type the debug info has by name only, read at its address
    (the pointer's value, for ``*pointer``) by the catalog's layout (catalog.declared) once
    its library is this process's."""
    holder = followed if followed is not None else value  # (*pointer to it is no value)
    readout.check_declared(matrix_type, lambda: loaded_files(holder.GetTarget()),
                           lambda: producers.incomplete_message(holder))
    address = followed.GetValueAsUnsigned() if followed is not None else value.GetLoadAddress()
    if address in (0, lldb.LLDB_INVALID_ADDRESS):  # in registers, a null pointer, ...
        raise readout.Unreadable(value.GetError().GetCString() or
                                 "value not in memory, and the debug info has %s by name only"
                                 % value.GetTypeName())
    needed = readout.bytes_needed(matrix_type)
    error = lldb.SBError()
    raw = holder.GetProcess().ReadMemory(address, needed, error)
    if raw is None or not error.Success() or len(raw) < needed:
        raise readout.unreadable(needed, address)
    return raw


def loaded_files(target):
    """The file names of the modules ``target`` has loaded (the program, its libraries)."""
    try:
        return [module.GetFileSpec().GetFilename() for module in target.module_iter()]
    except Exception:  # an invalid target: no library to trust
        return []


def _runtime_bytes(value, matrix_type):
    """A DYNAMIC value's numbers (readout.RuntimeBytes), read where its data pointer points
    with the shape and step its members hold."""
    header = {}
    fields = [(role, _header_field(value, where)) for role, where in matrix_type.pointer
              if not isinstance(where, int)]
    error = lldb.SBError()
    end = max([offset + size for _, (offset, size) in fields] or [0])
    own = value.GetNonSyntheticValue().GetData().ReadRawData(error, 0, end) if end else b""
    if own is None or not error.Success() or len(own) < end:
        raise readout.Unreadable(value.GetError().GetCString() or "value not available")
    order = "little" if value.GetTarget().GetByteOrder() == lldb.eByteOrderLittle else "big"
    for role, where in matrix_type.pointer:
        if isinstance(where, int):
            header[role] = where
    for role, (offset, size) in fields:
        header[role] = int.from_bytes(own[offset:offset + size], order, signed=role not in (
            "data", "step", "flags", "end"))
    found, address = readout.runtime_type(matrix_type, header)
    if found is None:
        return readout.runtime_bytes(b"", None)
    needed = readout.bytes_needed(found)
    error = lldb.SBError()
    raw = value.GetProcess().ReadMemory(address, needed, error)
    if raw is None or not error.Success() or len(raw) < needed:
        raise readout.unreadable(needed, address)
    return readout.runtime_bytes(raw, found)


def _header_field(value, path):
    """(byte offset, size) in ``value`` of its integer member ``path`` ("step.buf[0]"), found
    in its type (the providers read bytes and never evaluate); Unreadable when it has none."""
    names, _, index = path.partition("[")
    try:
        offset, member_type = walker.member_path(TYPES, value.GetType(), names)
    except walker.NoMember:
        raise readout.Unreadable("%s has no member %s" % (value.GetTypeName(), path)) from None
    if index:
        member_type = TYPES.target(member_type)
        offset += int(index.rstrip("]")) * TYPES.size(member_type)
    return offset, TYPES.size(member_type)


def _read_pointed(value, offset, needed):
    """``needed`` bytes where the pointer ``offset`` bytes into ``value`` points."""
    target = value.GetTarget()
    size = target.GetAddressByteSize()
    error = lldb.SBError()
    raw = value.GetData().ReadRawData(error, 0, offset + size)
    if raw is None or not error.Success() or len(raw) < offset + size:
        raise readout.Unreadable(value.GetError().GetCString() or "value not available")
    order = "little" if target.GetByteOrder() == lldb.eByteOrderLittle else "big"
    address = int.from_bytes(raw[offset:offset + size], order)
    raw = value.GetProcess().ReadMemory(address, needed, error) if address else None
    if raw is not None and error.Success() and len(raw) >= needed:
        return raw
    raise readout.unreadable(needed, address)


def _signature_kept(function):
    """Store ``function``'s signature on it, for LLDB to find without rebuilding it.

    LLDB asks ``inspect.signature`` of a summary function (and of a synthetic
    provider's ``num_children``) on every call, to learn whether it takes the
    options (``max_count``) argument; a stored ``__signature__``
    is returned as it is, where building one from the code object costs
    more than the summary's own Python (measured on LLDB 16).
    """
    function.__signature__ = inspect.signature(function)
    return function


@_signature_kept
def matrix_summary(valobj, internal_dict=None, options=None):
    """``type summary add -F``: the one-line summary, a marker, or "" (no summary).

    LLDB prints a returned None as the text "None"; "" lets it show the
    value's own children, as for a float[16] that is no transform.
    """
    try:
        value, matrix_type, followed = shown_matrix_value(valobj)
        if matrix_type is None:
            return ""
        data = read_matrix(value, matrix_type, followed)
        return readout.summary_or_marker(matrix_type, data, SETTINGS) or ""
    except readout.Unreadable as error:
        return str(error)
    except Exception as error:  # never a traceback into the debugger
        return readout.error_marker(error)


# the parts MatrixChildren makes, of every kind (rows are row0, row1, ...)
_PART_NAMES = readout.PART_NAMES


@_signature_kept
def part_summary(valobj, internal_dict=None, options=None):
    """The text of a part MatrixChildren made, "(0°, 0°, 30°)"; "" for any other array.

    Registered for the array types of every part's length that LLDB shows as
    their type name in IDE views (float[1] to float[3], double[1] to
    double[4]): a part made from data has no address, which no array of the
    user's program lacks.
    """
    try:
        name = valobj.GetName() or ""
        if (name not in _PART_NAMES and not name.startswith("row")) or \
                valobj.GetLoadAddress() != lldb.LLDB_INVALID_ADDRESS:
            return ""
        element = valobj.GetType().GetArrayElementType()
        code = "f" if element.GetBasicType() == lldb.eBasicTypeFloat else "d"
        count = valobj.GetByteSize() // element.GetByteSize()
        error = lldb.SBError()
        raw = valobj.GetData().ReadRawData(error, 0, valobj.GetByteSize())
        if not error.Success() or raw is None:
            return ""
        return readout.child_text(name, struct.unpack("=%d%s" % (count, code), raw), SETTINGS)
    except Exception as error:  # never a traceback into the debugger
        readout.debug_trail(error)
        return ""


class MatrixChildren:
    """``type synthetic add -l``: translation, rotation, scale, quaternion, row0..row3.

    Each part is a plain float[N] (double[N] for double matrices) whose
    children are its numbers; ``part_summary`` gives it its text, as GDB's
    children show: "(1, 2, 3)", "(0°, 0°, 30°)".

    A value that is no matrix after all (a regex matched a name the catalog
    rejects) or cannot be read keeps its own children.
    """

    # No update(): LLDB makes one provider per element of a printed vector
    # and calls update() on each, a Python call apiece, though only an
    # expanded value is asked for children.  Instead the parts are cached
    # against the bytes and settings they were computed from.

    def __init__(self, valobj, internal_dict=None):
        self.valobj = valobj
        self.parts = []
        self.computed_from = None

    def has_children(self):
        return True

    def _compute(self):
        try:
            value, matrix_type, followed = shown_matrix_value(self.valobj)
            if matrix_type is None:
                self.computed_from, self.parts = None, []
                return self.parts
            data = read_matrix(value, matrix_type, followed)
            key = (data, SETTINGS.reading_key())
            if key == self.computed_from:
                return self.parts
            self.computed_from, self.parts = key, []
            result = readout.decompose_data(matrix_type, data, SETTINGS)
            if result is None:
                return self.parts
            self.parts = [(name, numbers, matrix_type.scalar)
                          for name, numbers in readout.children(result)]
        except readout.Unreadable:
            self.computed_from, self.parts = None, []
        except Exception as error:
            readout.debug_trail(error)
            self.parts = []
        return self.parts

    def _raw(self):
        return self.valobj.GetNonSyntheticValue()

    @_signature_kept
    def num_children(self, max_count=None):
        try:
            return len(self._compute()) or self._raw().GetNumChildren()
        except Exception:
            return 0

    def get_child_index(self, name):
        try:
            for index, part in enumerate(self._compute()):
                if part[0] == name:
                    return index
            if not self.parts:
                return self._raw().GetIndexOfChildWithName(name)
        except Exception:
            pass
        return -1

    def get_child_at_index(self, index):
        try:
            parts = self._compute()
            if not parts:
                return self._raw().GetChildAtIndex(index)
            if not 0 <= index < len(parts):
                return None
            name, numbers, scalar = parts[index]
            return self._make_part(name, numbers, scalar)
        except Exception:
            return None

    def _make_part(self, name, numbers, scalar):
        target = self.valobj.GetTarget()
        sbtype = target.GetBasicType(_BASIC_TYPE_OF_SCALAR[scalar]).GetArrayType(len(numbers))
        data = lldb.SBData()
        error = lldb.SBError()
        # "+ 0.0" turns -0.0 into 0.0, which LLDB would print as "-0"
        packed = struct.pack("=%d%s" % (len(numbers), "f" if scalar == "float" else "d"),
                             *[number + 0.0 for number in numbers])
        data.SetData(error, packed, target.GetByteOrder(), target.GetAddressByteSize())
        return self.valobj.CreateValueFromData(name, data, sbtype)


class NoChildren:
    """``type synthetic add``: nothing to expand, for a reference or pointer to a matrix.

    On the command line a matrix shows its summary alone; LLDB still prints the
    members of what a reference at the top (``frame variable ref``) or a pointer
    given a depth (``-P 1``) refers to, whatever the summary says: this provider
    leaves it none, as GDB's ``print ref`` and ``print *ptr`` show the summary alone.
    """

    def __init__(self, valobj, internal_dict=None):
        pass

    def has_children(self):
        return False

    @_signature_kept
    def num_children(self, max_count=None):
        return 0

    def get_child_index(self, name):
        return -1

    def get_child_at_index(self, index):
        return None


def refers_to_matrix(sbtype):
    """True for a reference or pointer to a matrix of an enabled family (no plain array:
    those keep their elements)."""
    if sbtype.IsReferenceType():
        matrix_type = matrix_type_of(sbtype.GetDereferencedType())
    elif sbtype.IsPointerType():
        matrix_type = matrix_type_of(sbtype.GetPointeeType())
    else:
        return False
    return matrix_type is not None and matrix_type.family != catalog.ARRAY_FAMILY and \
        matrix_type.family not in disabled_families


def evaluation_error(value):
    """Why LLDB could not evaluate ``value``, in one line: the reason in its multi-line
    expression error ("use of undeclared identifier 'x'")."""
    text = value.GetError().GetCString()
    reasons = [line.split(": ")[-1] for line in (text or "").splitlines()
               if line.startswith("error:") and not line.endswith(":")]
    return reasons[-1] if reasons else (text or "no value").strip()
