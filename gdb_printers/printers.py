"""The pretty-printer collection ``matrix``: find a value's bytes, let debugger_common speak.

GDB calls the lookup for every value it prints, matrix or not, so the
common case -- a struct that is no matrix -- is two attribute reads and a
dictionary hit, and nothing here ever raises (a raising lookup makes GDB/MI
fail the whole parent's ``-var-list-children``).  Which type is a matrix is
debugger_common's catalog; this module only asks it, by the unqualified,
typedef-stripped type name after dereferencing references (libstdc++'s
practice).

GDB versions differ in what an IDE sees (measured on 13.1, 16.3 and 18.1):
GDB/MI before 16 shows a printer that has ``children`` as ``{...}`` and
never calls ``to_string``, so there the printer has no ``children`` at
all; GDB 16+ under MI and GDB's DAP show the summary and the children.
"""

import functools
import sys

import gdb
import gdb.printing

from debugger_common import catalog, readout, structure, walker
from debugger_common.settings import SETTINGS

COLLECTION = "matrix"

_STRUCT_CODES = (gdb.TYPE_CODE_STRUCT, gdb.TYPE_CODE_UNION)
_REFERENCE_CODES = tuple(getattr(gdb, name) for name in ("TYPE_CODE_REF", "TYPE_CODE_RVALUE_REF")
                         if hasattr(gdb, name))
_SCALARS = {4: "float", 8: "double"}
_CANDIDATE_CODES = frozenset(_STRUCT_CODES + (gdb.TYPE_CODE_TYPEDEF, gdb.TYPE_CODE_ARRAY,
                                              gdb.TYPE_CODE_PTR) + _REFERENCE_CODES)
_UNSEEN = object()


def _gdb_major():
    try:
        return int(gdb.VERSION.split(".")[0])
    except (ValueError, AttributeError):
        return 0


@functools.lru_cache(maxsize=None)
def top_interpreter():
    """The interpreter GDB was started with (mi, dap or console), from its command line,
    read on first need.

    GDB's Python API does not say; /proc does, on Linux.
    """
    try:
        with open("/proc/self/cmdline", "rb") as handle:
            words = handle.read().decode("utf-8", "replace").split("\0")
    except OSError:
        return "console"
    for position, word in enumerate(words):
        name = None
        if word.startswith(("--interpreter=", "-interpreter=", "-i=")):
            name = word.split("=", 1)[1]
        elif word in ("--interpreter", "-interpreter", "-i") and position + 1 < len(words):
            name = words[position + 1]
        if name:
            return "mi" if name.startswith("mi") else name
    return "console"


# GDB<16: GDB/MI shows to_string beside children from GDB 16 (measured on 16.3 and
# 18.1; 13.1 shows "{...}"); a behaviour, not a feature, so a version test
_MI_SHOWS_SUMMARY_WITH_CHILDREN = _gdb_major() >= 16


def in_ide_view():
    """True when values are shown in an IDE's variables view (MI or DAP) rather than typed."""
    return top_interpreter() in ("mi", "dap") or "gdb.dap" in sys.modules


def expandable():
    # SETTINGS.children, auto: where GDB shows both the summary and the children,
    # i.e. GDB 16+ under MI, and DAP; never on the CLI, where `print m` stays one line
    mode = SETTINGS.children
    if mode != "auto":
        return mode == "on"
    interpreter = top_interpreter()
    if interpreter == "dap" or "gdb.dap" in sys.modules:
        return True
    return interpreter == "mi" and _MI_SHOWS_SUMMARY_WITH_CHILDREN


_charsets = None  # the (host, target) charsets last seen


def follow_charsets():
    """Tell the core whether GDB's charsets can carry the degree sign.

    GDB encodes a printer's string in the target charset and shows it in
    the host charset; under the C locale both are ASCII, and a summary
    holding a degree sign fails to encode (the whole value is lost).  GDB
    has no event for `set host-charset`/`set target-charset`, so each
    summary compares the charsets' names with the last ones seen.
    """
    global _charsets
    try:
        names = (gdb.host_charset(), gdb.target_charset())  # GDB<12: no host_charset()
    except Exception:
        import locale
        names = (locale.getpreferredencoding(False),)
    if names != _charsets:
        _charsets = names
        readout.set_output_encoding(*names)


_HAS_VALUE_BYTES = hasattr(gdb.Value, "bytes")  # GDB<15: no Value.bytes


def value_bytes(value, count):
    """The first ``count`` bytes of ``value``: one memory read, or the value's own contents.

    readout.Unreadable when they are not there.
    """
    if not _HAS_VALUE_BYTES and value.is_lazy:
        # not fetched (the elements a container's printer yields): one read of the bytes
        # needed at its address, where a value in memory is (it cannot be optimized out)
        address = value.address
        if address is not None:
            return _read_memory(int(address), count)
    if value.is_optimized_out:
        raise readout.Unreadable("optimized out")
    if _HAS_VALUE_BYTES:
        # the value's contents: fetched already (GDB does before printing a value), else
        # fetched now, a third of the cost of read_memory (measured on GDB 18)
        try:
            contents = value.bytes
        except gdb.error:  # partly unavailable: what follows names what is missing
            contents = b""
        if len(contents) >= count:
            return contents[:count]
    address = value.address
    if address is not None:
        return _read_memory(int(address), count)
    # not in memory (a value returned in registers, a history value)
    try:
        if _HAS_VALUE_BYTES:
            return bytes(value.bytes[:count])
        size = value.type.sizeof
        as_array = value.cast(gdb.lookup_type("unsigned char").array(size - 1))
        # latin-1 turns each byte into one code point and back, unchanged
        return as_array.string("latin-1", length=size).encode("latin-1")[:count]
    except gdb.error as error:
        raise readout.Unreadable(str(error) or "value not readable") from None


def _read_memory(address, count):
    """``count`` bytes of the inferior's memory at ``address``; readout.Unreadable if not there."""
    try:
        return bytes(gdb.selected_inferior().read_memory(address, count))
    except (gdb.MemoryError, gdb.error, ValueError, OverflowError):
        raise readout.unreadable(count, address) from None


_NO_NUMBERS = (catalog.INCOMPLETE, catalog.UNRESOLVED)


def _type_name(value_type):
    """The name a marker gives a type: unqualified, typedefs stripped ("Hold1")."""
    stripped = value_type.strip_typedefs().unqualified()
    return stripped.tag or stripped.name or str(stripped)


def matrix_bytes(value, matrix_type):
    """The bytes the core unpacks: from the value's start to its last scalar.

    For a type whose scalars live behind a pointer member (Eigen::Map), from
    the address that member holds: one read there.
    """
    if matrix_type.kind in _NO_NUMBERS:
        incomplete = incomplete_message() if matrix_type.kind == catalog.INCOMPLETE else None
        raise readout.Unreadable(readout.kind_problem(matrix_type, _type_name(value.type),
                                                      incomplete))
    if matrix_type.kind == catalog.DYNAMIC:
        return _runtime_bytes(value, matrix_type)
    if matrix_type.declared is not None:
        return _declared_bytes(value, matrix_type)
    needed = readout.bytes_needed(matrix_type)
    if matrix_type.pointer is not None:
        try:
            target = value
            for name in matrix_type.pointer.split("."):
                target = target[name]
            target = target.dereference()
        except gdb.error as error:
            raise readout.Unreadable(str(error) or "value not readable") from None
        return value_bytes(target, needed)
    return value_bytes(value, readout.declared_needed(matrix_type, value.type.sizeof))


def _declared_bytes(value, matrix_type):
    """The bytes of a value whose type the debug info has by name only, read at its address
    by the catalog's layout (catalog.declared) once its library is this process's."""
    readout.check_declared(matrix_type, loaded_files, incomplete_message)
    if value.address is None:  # no memory to read the catalog's size from
        raise readout.Unreadable("value not in memory, and the debug info has %s by name only"
                                 % _type_name(value.type))
    return value_bytes(value, readout.bytes_needed(matrix_type))


def loaded_files():
    """The file names of the objfiles GDB has loaded (the program, its shared libraries)."""
    try:
        return [objfile.filename for objfile in gdb.objfiles()]
    except (gdb.error, RuntimeError):
        return []


def _runtime_bytes(value, matrix_type):
    """A DYNAMIC value's numbers (readout.RuntimeBytes), read where its data pointer points
    with the shape and step its members hold."""
    try:
        header = {role: where if isinstance(where, int) else int(_member_at(value, where))
                  for role, where in matrix_type.pointer}
    except gdb.error as error:
        raise readout.Unreadable(str(error) or "value not readable") from None
    found, address = readout.runtime_type(matrix_type, header)
    if found is None:
        return readout.runtime_bytes(b"", None)
    return readout.runtime_bytes(_read_memory(address, readout.bytes_needed(found)), found)


def _member_at(value, path):
    """The member ``path`` ("step.buf[0]") of ``value``."""
    for name in path.split("."):
        name, _, index = name.partition("[")
        value = value[name]
        if index:
            value = value[int(index.rstrip("]"))]
    return value


def incomplete_message():
    """readout.incomplete_message for the producer (``Symtab.producer``) of the selected
    frame's compilation unit, else of main's."""
    producers = []
    try:
        symtab = gdb.selected_frame().find_sal().symtab
        if symtab is not None and symtab.producer:
            producers.append(symtab.producer)
    except (gdb.error, RuntimeError, AttributeError):
        pass
    if not producers:
        try:
            main = gdb.lookup_global_symbol("main")
            if main is not None and main.symtab is not None and main.symtab.producer:
                producers.append(main.symtab.producer)
        except (gdb.error, RuntimeError, AttributeError):
            pass
    return readout.incomplete_message(producers)


class MatrixPrinter:
    """A matrix's summary line, and nothing to expand (what GDB/MI before 16 can show)."""

    def __init__(self, value, matrix_type, prefix="", data=None):
        self._value = value
        self._matrix_type = matrix_type
        self._prefix = prefix
        self._data = data
        self._parts = None

    def _summary_and_children(self, with_children=True):
        if self._parts is None:
            try:
                follow_charsets()
                data = self._data
                if data is None:
                    data = matrix_bytes(self._value, self._matrix_type)
                summary, parts = readout.summary_and_children(self._matrix_type, data, SETTINGS,
                                                              with_children)
                if summary is None:  # an array that stopped being a transform
                    summary = readout.marker("not a transform")
            except readout.Unreadable as error:
                summary, parts = str(error), []
            except Exception as error:  # never a traceback into GDB
                summary, parts = readout.error_marker(error), []
            self._parts = (self._prefix + summary, parts)
        return self._parts

    def to_string(self):
        return self._summary_and_children(with_children=False)[0]


class ExpandableMatrixPrinter(MatrixPrinter):
    """The summary, and translation, rotation, scale, quaternion and rows on expand."""

    def to_string(self):
        return self._summary_and_children()[0]

    def children(self):
        for name, numbers in self._summary_and_children()[1]:
            yield name, text_value(readout.child_text(name, numbers, SETTINGS))


# Children are text.  A Python str child reaches GDB/MI as a blank "char [N]";
# a char vector with a printer of its own shows as text (measured on 13.1).
_texts = {}
_TEXTS_KEPT = 4096
_char_vectors = {}


def text_value(text):
    encoded = text.encode("utf-8")
    if len(_texts) >= _TEXTS_KEPT:
        _texts.clear()
    _texts[encoded] = text
    vector = _char_vectors.get(len(encoded))
    if vector is None:
        vector = _char_vectors[len(encoded)] = _text_byte().vector(len(encoded) - 1)
    return gdb.Value(encoded, vector)


def _text_byte():
    """A byte's type for a text child: C's char, where the language's char is one; Rust's
    char is four bytes (a Unicode scalar), so there C's unsigned char, which GDB knows in
    every language."""
    found = gdb.lookup_type("char")
    return found if found.sizeof == 1 else gdb.lookup_type("unsigned char")


class TextPrinter:
    def __init__(self, text):
        self._text = text

    def to_string(self):
        return self._text


def _text_child(value, array_type):
    """The TextPrinter for a child ``text_value`` made, or None."""
    if value.address is not None or not _texts:
        return None
    element = array_type.target()
    if element.sizeof != 1 or element.code != gdb.TYPE_CODE_INT:
        return None
    try:
        text = _texts.get(value_bytes(value, array_type.sizeof))
    except readout.Unreadable:
        return None
    return TextPrinter(text) if text is not None else None


class FamilyPrinter(gdb.printing.SubPrettyPrinter):
    """One family (glm, eigen, ...): a name and an ``enabled`` flag for `disable pretty-printer`."""


class MatrixCollection(gdb.printing.PrettyPrinter):
    """The lookup: one collection, a sub-printer per family of the core's catalog."""

    def __init__(self):
        super().__init__(COLLECTION, [FamilyPrinter(family) for family in catalog.FAMILIES])
        self._families = {printer.name: printer for printer in self.subprinters}
        # type name (struct, union or typedef) -> MatrixType or None, emptied by the catalog
        # whenever a registration may make a name a matrix
        self._by_name = catalog.REGISTRATIONS.cache()
        self.lookup = _lookup_function(self)

    def __call__(self, value):
        return self.lookup(value)

    def _lookup(self, value, value_type, code):
        if code in _REFERENCE_CODES:
            value = value.referenced_value()
            value_type = value.type
            code = value_type.code
        if code == gdb.TYPE_CODE_PTR:
            return self._pointer(value, value_type) if in_ide_view() else None
        if code == gdb.TYPE_CODE_ARRAY:
            return self._array(value, value_type)
        matrix_type = self._named(value_type, code)
        if matrix_type is None:
            return None
        if code == gdb.TYPE_CODE_TYPEDEF and matrix_type.family == catalog.ARRAY_FAMILY:
            stripped = value_type.strip_typedefs()
            if stripped.code == gdb.TYPE_CODE_ARRAY:
                return self._array(value, stripped)
        if matrix_type.layout is None or matrix_type.rule is not None:
            # std::array (a plain array in a struct), a type recognised by its structure, a
            # matrix whose shape lives in the value (DYNAMIC)
            return self._checked(value, matrix_type)
        return self._printer(value, matrix_type)

    def _named(self, value_type, code):
        """The MatrixType of a struct or typedef type, or None; cached by name."""
        name = value_type.name
        matrix_type = self._by_name.get(name, _UNSEEN)
        if matrix_type is _UNSEEN:
            matrix_type = _classify(value_type)
            if name is not None:
                self._by_name[name] = matrix_type
        if matrix_type is None or not self._families[matrix_type.family].enabled:
            return None
        return matrix_type

    def _printer(self, value, matrix_type, prefix="", data=None):
        printer_class = ExpandableMatrixPrinter if expandable() else MatrixPrinter
        return printer_class(value, matrix_type, prefix, data)

    def _array(self, value, array_type):
        if value_type_is_text_candidate(array_type):
            return _text_child(value, array_type)
        return self._checked(value, array_matrix_type(array_type))

    def _checked(self, value, matrix_type, prefix=""):
        """A plain array's printer (or a structure's, a dynamic matrix's), only when its
        numbers form a transform."""
        if matrix_type is None or not self._families[matrix_type.family].enabled or \
                (SETTINGS.arrays == "off" and matrix_type.layout is None and
                 matrix_type.kind == catalog.MATRIX):
            return None
        try:
            data = matrix_bytes(value, matrix_type)
        except readout.Unreadable as error:
            if matrix_type.kind == catalog.DYNAMIC:  # a null or dangling data pointer
                return TextPrinter(prefix + str(error))
            return None  # GDB's own output says what is wrong with a plain array
        try:
            if not readout.is_transform(matrix_type, data, SETTINGS):
                return None  # numbers that are no transform keep GDB's output
        except ValueError:
            return None
        return self._printer(value, matrix_type, prefix, data)

    def _pointer(self, value, pointer_type):
        """In an IDE's view a pointer to a matrix shows the address and the summary."""
        target = pointer_type.target()
        code = target.code
        if code not in _STRUCT_CODES and code != gdb.TYPE_CODE_TYPEDEF:
            return None
        matrix_type = self._named(target, code)
        if matrix_type is None:
            return None
        address = int(value)
        if address == 0:
            return None
        prefix = "0x%x " % address
        if matrix_type.layout is None or matrix_type.rule is not None:  # as _lookup decides
            return self._checked(value.dereference(), matrix_type, prefix)
        return self._printer(value.dereference(), matrix_type, prefix)


def _lookup_function(collection):
    """The function gdb.pretty_printers holds for ``collection``: GDB calls it for every value.

    A function rather than the collection object: GDB calls a function faster
    than an object's ``__call__`` (measured: 2-3% of printing 10 000 plain
    structs).  It carries the collection's name, ``enabled`` flag and
    sub-printers, which `info pretty-printer` and `enable|disable
    pretty-printer` read and set.
    """

    def lookup(value):
        # the hot path: most values GDB asks about are scalars or structs that
        # are no matrix -- answer those with one set test or one dictionary hit
        try:
            value_type = value.type
            code = value_type.code
            if code not in _CANDIDATE_CODES:
                return None
            if code in _STRUCT_CODES:
                matrix_type = collection._by_name.get(value_type.name, _UNSEEN)
                if matrix_type is None:
                    return None
                if matrix_type is not _UNSEEN and matrix_type.layout is not None and \
                        matrix_type.rule is None:
                    # a struct seen before to be a matrix: what _lookup would decide
                    if not collection._families[matrix_type.family].enabled:
                        return None
                    return collection._printer(value, matrix_type)
            return collection._lookup(value, value_type, code)
        except Exception as error:  # a raising lookup breaks GDB/MI's -var-list-children
            readout.debug_trail(error)
            return None

    lookup.name = collection.name
    lookup.enabled = True
    lookup.subprinters = collection.subprinters
    return lookup


def value_type_is_text_candidate(array_type):
    return bool(_texts) and array_type.target().sizeof == 1


def _classify(value_type):
    """The core's verdict on a struct, union or typedef type: a typedef's own name first
    (catalog.classify_typedef), then the type it names."""
    stripped = value_type.strip_typedefs().unqualified()
    found = _classify_stripped(stripped)
    if value_type.code == gdb.TYPE_CODE_TYPEDEF:
        named = catalog.classify_typedef(value_type.name, stripped.sizeof, found)
        if named is not None:
            return _resolved(named, stripped)
    return found


def _classify_stripped(stripped):
    if stripped.code == gdb.TYPE_CODE_ARRAY:
        return array_matrix_type(stripped)
    if stripped.code not in _STRUCT_CODES:
        return None
    name = stripped.tag or stripped.name
    if not name:
        return None
    if not stripped.sizeof:  # a declaration only (clang's -fno-standalone-debug)
        return catalog.declared(name)  # the catalog's layout where it is fixed, else a marker
    found = _resolved(catalog.classify(name, stripped.sizeof), stripped)
    # a catalog name whose members this type lacks is another type of that name (a `Matrix`
    # that is not raylib's): its structure may still say what it is
    return found if found is not None else structure.classify(GDB_TYPES, stripped, name)


def _resolved(found, stripped):
    """``found`` with its member paths turned into offsets in ``stripped`` (catalog.resolve)."""
    if found is None or found.members is None:
        return found
    return catalog.resolve(found, lambda path: walker.member_offset(GDB_TYPES, stripped, path))


class GdbTypes:
    """GDB's side of debugger_common.walker's interface: types, memory, the catalog."""

    _KINDS = {gdb.TYPE_CODE_PTR: "pointer", gdb.TYPE_CODE_ARRAY: "array",
              gdb.TYPE_CODE_STRUCT: "struct", gdb.TYPE_CODE_UNION: "struct"}

    def kind(self, gdb_type):
        return self._KINDS.get(gdb_type.strip_typedefs().code)

    def name(self, gdb_type):
        return str(gdb_type)

    def size(self, gdb_type):
        return gdb_type.sizeof

    def target(self, gdb_type):
        return gdb_type.strip_typedefs().target()

    _SCALAR_CODES = {gdb.TYPE_CODE_INT, gdb.TYPE_CODE_BOOL, gdb.TYPE_CODE_CHAR,
                     gdb.TYPE_CODE_ENUM}

    def scalar(self, gdb_type):
        stripped = gdb_type.strip_typedefs()
        if stripped.code == gdb.TYPE_CODE_FLT:
            return _SCALARS.get(stripped.sizeof, "long double")
        return "integer" if stripped.code in self._SCALAR_CODES else None

    def fields(self, gdb_type):
        stripped = gdb_type.strip_typedefs()
        if stripped.code not in _STRUCT_CODES:
            return ()
        return [(field.name, field.bitpos // 8, field.type, field.is_base_class)
                for field in stripped.fields() if hasattr(field, "bitpos")]  # not static

    def read(self, address, size):
        return memoryview(gdb.selected_inferior().read_memory(address, size))  # no copy

    @property
    def byte_order(self):  # GDB's Python API does not say; `show endian` does
        return "big" if "big endian" in gdb.execute("show endian", to_string=True) else "little"

    def matrix_type(self, gdb_type):
        return _classify(gdb_type)

    def incomplete_message(self, gdb_type):
        return incomplete_message()

    def loaded_files(self):
        return loaded_files()


GDB_TYPES = GdbTypes()


def array_matrix_type(array_type):
    """A float or double array of one of catalog.ARRAY_SHAPES -> its MatrixType, else None."""
    dimensions, scalar = _array_dimensions(array_type)
    return catalog.array_type(scalar, dimensions) if scalar is not None else None


def _array_dimensions(array_type):
    """(dimensions, "float" or "double") of a plain array type (or a scalar); ((), None) else."""
    dimensions = []
    element = array_type
    while element.code == gdb.TYPE_CODE_ARRAY and len(dimensions) < catalog.ARRAY_RANK:
        element_size = element.target().sizeof
        if element_size <= 0:
            return (), None
        dimensions.append(element.sizeof // element_size)
        element = element.target().strip_typedefs()
    if element.code != gdb.TYPE_CODE_FLT:
        return (), None
    return tuple(dimensions), _SCALARS.get(element.sizeof)


def decayed_array_type(pointer_type):
    """float[16] for a float *, double[4][4] for a double (*)[4]; None for other pointers."""
    target = pointer_type.target().strip_typedefs()
    inner, scalar = _array_dimensions(target)
    dimensions = catalog.decayed_array_dimensions(inner) if scalar is not None else None
    return target.array(dimensions[0] - 1) if dimensions is not None else None


@functools.lru_cache(maxsize=None)
def collection():
    """The one MatrixCollection of this GDB."""
    return MatrixCollection()


def install():
    """Put the collection into gdb.pretty_printers once (loading twice changes nothing)."""
    printer = collection()
    follow_charsets()
    if printer.lookup not in gdb.pretty_printers:
        gdb.printing.register_pretty_printer(None, printer.lookup, replace=True)
    return printer


def set_family_enabled(family, enabled):
    """`matrix enable|disable FAMILY`: what `enable|disable pretty-printer global
    matrix;FAMILY` does -- the family's sub-printer's flag."""
    collection()._families[family].enabled = enabled


def lookup_matrix(value):
    """(value, MatrixType) for a matrix, a reference or pointer to one, or a plain array.

    For the ``matrix`` command and the convenience functions: plain arrays
    are matrices here whatever their numbers, and disabled families count.
    Returns (value, None) when it is no matrix.
    """
    value_type = value.type.strip_typedefs()
    if value_type.code in _REFERENCE_CODES:
        value = value.referenced_value()
    elif value_type.code == gdb.TYPE_CODE_PTR:
        value = value.dereference()
    return value, _classify(value.type.unqualified())


def read_or_say_why(read, *arguments, prefix=""):
    """``read(*arguments)`` for a command; None once it has written why a value cannot be read.

    An unreadable value's marker is the command's output (after ``prefix``);
    a gdb.error becomes a one-line gdb.GdbError, never a traceback; any other error the
    one-line error marker (its trail under ``set matrix debug on``).
    """
    try:
        return read(*arguments)
    except readout.Unreadable as error:
        gdb.write("%s%s\n" % (prefix, error))
    except gdb.GdbError:
        raise
    except gdb.error as error:
        raise gdb.GdbError(str(error)) from None
    except ValueError:  # the commands' own (matrix diff reports it)
        raise
    except Exception as error:  # never a Python exception into GDB
        gdb.write("%s%s\n" % (prefix, readout.error_marker(error)))
    return None
