"""What the debugger adapters call for a value: bytes in, strings and numbers out.

The GDB printers and LLDB formatters find a value's type and bytes; all
else -- unpacking, deciding whether a plain array is a transform, the
summary, the children, the ``matrix`` command's report, the error markers
-- is here, once.  Nothing here raises into a debugger: the ``*_or_marker``
functions return a one-line ``<matrix: ...>`` marker instead.
"""

from __future__ import annotations

import re
import struct
import sys
import traceback

from matrix_decompose import diff, document
from matrix_decompose.decomposition import decompose
from matrix_decompose.formatting import degree_sign, encodes_degree_sign, triple
from matrix_decompose.plain_affine import plain_summary
from matrix_decompose.planar import decompose_planar
from matrix_decompose.quaternion import (read_axis_angle, read_dual_quaternion,
                                         read_quaternion, read_rotator, read_trs)

from matrix_decompose.layout import COLUMN_MAJOR, ROW_MAJOR

from . import catalog, structure
from .catalog import array_layout, assumed_layout
from .catalog.model import strided
from .settings import SETTINGS

TYPE_CHECKING = False  # typing for the type checker only: the debuggers never import it for us
if TYPE_CHECKING:
    from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence, Tuple, Union

    from .catalog import MatrixType
    from .settings import Settings

    Data = Union[bytes, bytearray, memoryview]  # a value's bytes, as the adapters read them


# Whether the debugger's output can carry the degree sign; the adapters say
# so (GDB's host charset, LLDB's locale).  Where it cannot, summaries write
# "deg" as `ascii on` does, instead of failing to encode the whole value.
_degree_encodable = True


def set_output_encoding(*encodings: Optional[str]) -> bool:
    """Tell the core the output's charsets; return whether all can encode the degree sign."""
    encodable = bool(encodings) and all(encodes_degree_sign(encoding) for encoding in encodings)
    global _degree_encodable
    _degree_encodable = encodable
    return encodable


def ascii_output(settings: Settings = SETTINGS) -> bool:
    """True when summaries must write "deg": `ascii on`, or an output that cannot encode it."""
    return settings.ascii or not _degree_encodable


def marker(message: str) -> str:
    """The one-line marker shown in place of a summary."""
    return "<matrix: %s>" % message


def error_text(error: BaseException) -> str:
    """What an exception says, or its class's name when it says nothing."""
    return str(error) or type(error).__name__


def debug_trail(error: BaseException, settings: Settings = SETTINGS) -> None:
    """With the ``debug`` setting on, write ``error``'s traceback to stderr: an exception
    caught at a debugger boundary is silence for users, a trail for us."""
    if settings.debug:
        try:
            sys.stderr.write("matrix debug: " + "".join(traceback.format_exception(
                type(error), error, error.__traceback__)))
        except Exception:  # noqa: BLE001 -- the trail must not cost the caller its answer
            pass


def error_marker(error: BaseException, settings: Settings = SETTINGS) -> str:
    """The marker for an exception caught at a debugger boundary (its trail under ``debug``)."""
    debug_trail(error, settings)
    return marker(error_text(error))


class Unreadable(Exception):
    """A value's bytes cannot be had; ``str(error)`` is the marker to show in their place.

    Raised by both adapters' readers (GDB's ``matrix_bytes``, LLDB's ``read_matrix``).
    """

    def __init__(self, message: str) -> None:
        super().__init__(marker(message))


def unreadable(byte_count: int, address: Optional[int]) -> Unreadable:
    """The Unreadable for ``byte_count`` bytes at ``address`` that memory would not give."""
    return Unreadable("cannot read %d bytes at %s" % (byte_count, _hex(address)))


def _hex(address):
    try:
        return "0x%x" % int(address)
    except (TypeError, ValueError):
        return str(address)


class RuntimeBytes(bytes):
    """The numbers of a DYNAMIC value (a matrix whose shape lives in the value), read where
    its data pointer points; ``matrix_type`` is theirs, None when the value's shape or type
    is no transform's (the debugger's own display is kept)."""

    matrix_type = None  # type: Optional[MatrixType]


def runtime_bytes(raw: bytes, matrix_type: Optional[MatrixType]) -> RuntimeBytes:
    """RuntimeBytes of ``raw`` for ``matrix_type`` (see runtime_type)."""
    found = RuntimeBytes(raw)
    found.matrix_type = matrix_type
    return found


RUNTIME_SHAPES = ((4, 4), (3, 4), (3, 3))
_CV_DEPTHS = {5: "float", 6: "double"}  # CV_32F, CV_64F (flags & CV_MAT_DEPTH_MASK)


def runtime_type(matrix_type: MatrixType, header: Dict[str, int]
                 ) -> Tuple[Optional[MatrixType], Optional[int]]:
    """(the MatrixType of a DYNAMIC value's numbers, their address) from ``header`` (role ->
    the number the adapter read off the value, see catalog.model), or (None, None) when
    its shape (4x4, 3x4 or 3x3), scalar (cv::Mat: float or double, one channel) or
    dimensions are no transform's.  Unreadable for a null data pointer or a step that does
    not fit a row (a column, column-major) of its scalars, or that takes the rows past the
    data's ``end`` (cv::Mat's dataend).

    >>> runtime_type(catalog.classify("cv::Mat"), {"data": 64, "rows": 3, "cols": 3,
    ...     "row-major": 1, "dims": 2, "flags": 0x42FF4006, "step": 32})[0].elements[:4]
    (0, 8, 16, 32)
    """
    rows, columns = header["rows"], header["cols"]
    scalar = matrix_type.scalar
    if "flags" in header:
        flags = header["flags"]
        scalar = _CV_DEPTHS.get(flags & 7) if (flags >> 3) & 511 == 0 else None
    if (rows, columns) not in RUNTIME_SHAPES or scalar is None or header.get("dims", 2) != 2:
        return None, None
    address = header["data"]
    if not address:
        raise Unreadable("%dx%d matrix whose data pointer is null" % (rows, columns))
    size = catalog.SCALAR_SIZES[scalar]
    layout = ROW_MAJOR if header["row-major"] else COLUMN_MAJOR
    inner = columns if header["row-major"] else rows
    step = header["step"] if "step" in header else (header.get("outer") or inner) * size
    if step < inner * size or step % size:
        raise Unreadable("a step of %d bytes does not fit %d %ss" % (step, inner, scalar))
    strides = (step, size) if header["row-major"] else (size, step)
    found = strided(matrix_type.family, scalar, (rows, columns), layout, *strides)
    end = header.get("end")
    if end is not None and address + found.bytes_needed > end:
        raise Unreadable("a step of %d bytes takes %d rows past the data's end" % (step, rows))
    return found, address


def _at_run_time(matrix_type, data):
    """(the MatrixType and bytes to unpack): a DYNAMIC value's are those its bytes carry."""
    if matrix_type.kind == catalog.DYNAMIC:
        if getattr(data, "matrix_type", None) is None:
            raise ValueError("no transform's shape")
        return data.matrix_type, data
    return matrix_type, data


def unpack(matrix_type: MatrixType, data: Data) -> Tuple[float, ...]:
    """The numbers of ``matrix_type`` in ``data`` (bytes from the start of the value).

    Scattered elements (strides, members) come from one unpack of the whole
    range they span, then picked in the kind's order.
    """
    try:
        layout, end, picks = _unpackers[matrix_type]
    except KeyError:
        problem = kind_problem(matrix_type)
        if problem is not None:
            raise ValueError(problem) from None
        layout, end, picks = _unpackers[matrix_type] = _unpacker(matrix_type)
    if len(data) < end:
        raise ValueError(size_problem(len(data), matrix_type))
    values = layout.unpack_from(data, matrix_type.offset)
    if picks is None:
        return values
    return tuple([values[index] for index in picks])


def _unpacker(matrix_type):
    code = "f" if matrix_type.scalar == "float" else "d"
    if matrix_type.elements is None:
        layout = struct.Struct("=%d%s" % (matrix_type.count, code))
        return layout, matrix_type.bytes_needed, None
    size = catalog.SCALAR_SIZES[matrix_type.scalar]
    start = matrix_type.offset
    if any((element - start) % size or element < start for element in matrix_type.elements):
        raise ValueError("elements not on %d-byte steps from offset %d" % (size, start))
    layout = struct.Struct("=%d%s" % ((max(matrix_type.elements) - start) // size + 1, code))
    return (layout, matrix_type.bytes_needed,
            tuple((element - start) // size for element in matrix_type.elements))


_unpackers: dict = {}  # MatrixType -> (struct.Struct, bytes needed, indices picked or None)


def bytes_needed(matrix_type: MatrixType) -> int:
    """``matrix_type.bytes_needed``, worked out once per type: adapters ask it for every value."""
    try:
        return _bytes_needed[matrix_type]
    except KeyError:
        needed = _bytes_needed[matrix_type] = matrix_type.bytes_needed
        return needed


_bytes_needed: dict = {}  # MatrixType -> bytes_needed


def size_problem(size: int, matrix_type: MatrixType) -> Optional[str]:
    """"68 bytes where 128 are needed" if ``size`` bytes can't hold ``matrix_type``; else None."""
    needed = matrix_type.bytes_needed
    return "%d bytes where %d are needed" % (size, needed) if size < needed else None


def _layout(matrix_type, values, settings):
    """The type's layout; for a plain array, the one its numbers fit (None: no transform)."""
    if matrix_type.layout is not None:
        return matrix_type.layout
    return array_layout(values, settings.arrays)


def _assumption(matrix_type, result, settings):
    """The layout ``result``, the reading of a plain array, assumed (see
    catalog.assumed_layout), else None: read off the reading, not decided again."""
    if matrix_type.layout is not None:
        return None
    return result.layout if assumed_layout(result.values, result.layout, settings.arrays) \
        else None


ASSUMED = " (%s assumed)"
# a type the debug info has by name only, read by the catalog's layout (catalog.declared)
CATALOG_LAYOUT = " (layout from the catalog)"
CATALOG_LAYOUT_NOTE = "from the catalog (%d bytes): the debug info has the type's name only"
CATALOG_LAYOUT_REPORT = "  layout:      " + CATALOG_LAYOUT_NOTE
RECOGNISED_REPORT = "  recognised:  by its structure: %s"
ASSUMED_REPORT = ("  assumed:     %s (the other layout fits too and reads differently; "
                  "the arrays setting picks one)")


def is_transform(matrix_type: MatrixType, data: Data, settings: Settings = SETTINGS) -> bool:
    """False for a plain array, or a type recognised by its structure, whose numbers form no
    transform (it keeps the debugger's output)."""
    if matrix_type.kind == catalog.DYNAMIC:
        return getattr(data, "matrix_type", None) is not None
    values = unpack(matrix_type, data)
    if matrix_type.rule is not None and matrix_type.layout is not None:
        return structure.forms_transform(matrix_type, values)
    return _layout(matrix_type, values, settings) is not None


def decompose_data(matrix_type: MatrixType, data: Data, settings: Settings = SETTINGS,
                   order: Optional[str] = None, layout: Optional[str] = None,
                   depth: Optional[str] = None, angles: Optional[str] = None) -> Any:
    """The reading of the transform in ``data``, or None for an array that is no transform.

    A Decomposition for matrices; a QuaternionReading, PlanarDecomposition or
    RotatorReading for the other kinds.  ``depth`` (else the setting) "auto"
    is the family's own (catalog.DEFAULT_DEPTH); ``order`` and ``angles`` default to the
    settings'.
    """
    matrix_type, data = _at_run_time(matrix_type, data)
    values = unpack(matrix_type, data)
    kind = matrix_type.kind
    angles = angles or settings.angles
    if kind != catalog.MATRIX:
        return _read_kind(kind, values, order or settings.order, matrix_type.dtype, angles)
    layout = layout or _layout(matrix_type, values, settings)
    if layout is None:
        return None
    depth = depth or settings.depth
    if depth == "auto":
        depth = matrix_type.depth
    return decompose(values, layout=layout, order=order or settings.order,
                     dtype=matrix_type.dtype, depth=depth, angles=angles)


def _read_kind(kind, values, order, dtype, angles):
    if kind == catalog.QUATERNION:
        return read_quaternion(values, order, dtype, angles=angles)
    if kind == catalog.TRS:
        return read_trs(values, order, dtype, angles)
    if kind == catalog.RIGID:  # a pose: a TRS of scale 1
        return read_trs(tuple(values) + (1.0, 1.0, 1.0), order, dtype, angles)
    if kind == catalog.PLANAR:
        return decompose_planar(values, dtype)
    if kind == catalog.ROTATOR:
        return read_rotator(values, dtype)
    if kind == catalog.DUAL_QUATERNION:
        return read_dual_quaternion(values, order, dtype, angles)
    if kind == catalog.AXIS_ANGLE:
        return read_axis_angle(values, order, dtype, angles)
    if kind == catalog.SINE_COSINE:  # Box2D's form with no translation
        return decompose_planar((0.0, 0.0) + tuple(values), dtype)
    raise ValueError(INCOMPLETE_MESSAGE if kind == catalog.INCOMPLETE else
                     "unknown kind %r" % (kind,))


INCOMPLETE_MESSAGE = "incomplete type: build with -fstandalone-debug"  # clang's hint
# g++ writes every definition it compiles, except a class with a vtable, whose body it writes
# only where the vtable is (VTK's classes: in the library) unless -femit-class-debug-always
INCOMPLETE_DECLARED = "incomplete type: no definition in its debug info (g++ writes a class " \
    "with a vtable only where its vtable is: build with -femit-class-debug-always; else the " \
    "program only declares it)"
INCOMPLETE_UNKNOWN = "incomplete type: its definition is not in the debug info (clang: build " \
    "with -fstandalone-debug; g++: build with -femit-class-debug-always, or it is only " \
    "declared in this program)"

_CLANG = re.compile(r"\bclang version\b")
_GCC = re.compile(r"^GNU (?:C|C\+\+|Fortran|Objective)")


def compiler(producers: Iterable[Optional[str]]) -> Optional[str]:
    """"clang", "g++" or None (neither, or both) from DW_AT_producer texts."""
    found = set()
    for producer in producers:
        if _CLANG.search(producer or ""):
            found.add("clang")
        elif _GCC.search(producer or ""):
            found.add("g++")
    return found.pop() if len(found) == 1 else None


def incomplete_message(producers: Iterable[Optional[str]] = ()) -> str:
    """The incomplete-type marker text with the hint for the compiler that wrote the debug
    info: clang leaves out the bodies of classes whose key function is elsewhere
    (-fno-standalone-debug); g++ writes every definition it compiles but those of classes
    whose vtable is elsewhere (without -femit-class-debug-always), so there the type has a
    vtable in a library, or is only declared."""
    return {"clang": INCOMPLETE_MESSAGE, "g++": INCOMPLETE_DECLARED}.get(
        compiler(producers) or "", INCOMPLETE_UNKNOWN)


def no_member(type_name: Optional[str], path: str) -> str:
    """"Hold1 has no member nope": a registration names a member its type lacks."""
    return "%s has no member %s" % (type_name, path)


def kind_problem(matrix_type: MatrixType, type_name: str = "the type",
                 incomplete: Optional[str] = None) -> Optional[str]:
    """Why a value of ``matrix_type`` has no numbers to read at all, or None: its body is
    missing from the debug info (``incomplete``: that message, the compiler's hint, else
    clang's), or it lacks a member its registration names (``unresolved``).  The adapters
    raise it as Unreadable before reading."""
    if matrix_type.kind == catalog.INCOMPLETE:
        return incomplete or INCOMPLETE_MESSAGE
    if matrix_type.kind == catalog.UNRESOLVED:
        return no_member(type_name, matrix_type.members[0][0])
    return None


def check_declared(matrix_type: MatrixType, loaded: Callable[[], Iterable[Optional[str]]],
                   incomplete: Callable[[], str]) -> None:
    """For a type the debug info has by name only (``matrix_type.declared``): Unreadable with
    the incomplete-type marker ``incomplete()`` unless the process's loaded files
    ``loaded()`` hold the library that fixes its layout (catalog.Declared.trusted) -- a
    class of that name from elsewhere is not taken for the catalog's."""
    if matrix_type.declared is not None and not matrix_type.declared.trusted(loaded()):
        raise Unreadable(incomplete())


def declared_needed(matrix_type: MatrixType, size: int) -> int:
    """The bytes to read of a value of ``matrix_type`` whose type is ``size`` bytes: the
    catalog's for a type the debug info has by name only (size 0), else at most ``size``."""
    needed = bytes_needed(matrix_type)
    return needed if matrix_type.declared is not None else min(needed, max(size, 0))


def summary_or_marker(matrix_type: MatrixType, data: Data, settings: Settings = SETTINGS) -> Optional[str]:
    """The summary line for ``data``; None for an array that is no transform; never raises."""
    return summary_and_children(matrix_type, data, settings, with_children=False)[0]


def children(result: Any) -> List[Tuple[str, Any]]:
    """[(name, numbers)] shown when a value is expanded: the reading's own (see each kind's
    ``children``)."""
    return result.children()


def summary_and_children(matrix_type: MatrixType, data: Data, settings: Settings = SETTINGS,
                         with_children: bool = True
                         ) -> Tuple[Optional[str], List[Tuple[str, Any]]]:
    """(summary, children(result)) from one decomposition, for views that expand a value.

    (None, []) for an array that is no transform; (marker, []) when the
    data cannot be taken apart; no children unless ``with_children``.  Never raises.
    """
    try:
        if not with_children:
            text = _plain_summary(matrix_type, data, settings)
            if text is not None:
                return text, []
        if (matrix_type.rule is not None or matrix_type.kind == catalog.DYNAMIC) and \
                not is_transform(matrix_type, data, settings):
            return None, []
        matrix_type, data = _at_run_time(matrix_type, data)
        result = decompose_data(matrix_type, data, settings)
        if result is None:
            return None, []
        text = result.summary(settings.precision, ascii_output(settings))
        if matrix_type.layout is None:
            assumed = _assumption(matrix_type, result, settings)
            if assumed is not None:
                text += ASSUMED % assumed
        if matrix_type.declared is not None:
            text += CATALOG_LAYOUT
        return text, result.children() if with_children else []
    except Exception as error:  # the debugger must never see a traceback
        return error_marker(error), []


def _plain_summary(matrix_type, data, settings):
    """The summary of a 4x4 whose reading is plain (matrix_decompose.plain_affine), else
    None: decided from the bytes at once, with what is known of the type decided once."""
    # keyed by the object (the adapters keep one per type): hashing a MatrixType's ten fields
    # costs more than the rest of the look-up
    known = _plain_unpackers.get(id(matrix_type))
    if known is None or known[0] is not matrix_type:
        if len(_plain_unpackers) >= _PLAIN_UNPACKERS_KEPT:
            _plain_unpackers.clear()
        known = _plain_unpackers[id(matrix_type)] = (matrix_type, _plain_unpacker(matrix_type))
    unpacker = known[1]
    if unpacker is None or len(data) < unpacker[2]:
        return None
    layout, offset, _, picks, dtype, depth = unpacker
    entries = layout.unpack_from(data, offset)
    if picks is not None:
        entries = [entries[index] for index in picks]
    if settings.depth != "auto":
        depth = settings.depth
    return plain_summary(entries, dtype, settings.order, settings.angles, depth,
                         settings.precision, settings.ascii or not _degree_encodable)


def _plain_unpacker(matrix_type):
    """(struct.Struct, offset, bytes needed, the indices that put the unpacked numbers column
    by column or None, dtype, the family's depth) for a 4x4 matrix type of fixed layout
    read as a summary line at once, else None (every other type: see summary_and_children)."""
    if matrix_type.kind != catalog.MATRIX or matrix_type.shape != (4, 4) or \
            matrix_type.layout not in (COLUMN_MAJOR, ROW_MAJOR) or matrix_type.rule is not None \
            or matrix_type.members is not None or matrix_type.declared is not None:
        return None  # a declared type's line says its layout came from the catalog
    try:
        layout, end, picks = _unpacker(matrix_type)
    except ValueError:
        return None
    if matrix_type.layout == ROW_MAJOR:
        by_rows = picks or tuple(range(16))
        picks = tuple(by_rows[4 * row + column] for column in range(4) for row in range(4))
    return layout, matrix_type.offset, end, picks, matrix_type.dtype, matrix_type.depth


_plain_unpackers: dict = {}  # id(MatrixType) -> (the MatrixType, _plain_unpacker(it))
_PLAIN_UNPACKERS_KEPT = 1024


QUANTITIES = ("finite", "translation", "rotation", "scale", "determinant")


def quantity(matrix_type: MatrixType, data: Data, name: str, index: int = 0,
             settings: Settings = SETTINGS) -> float:
    """One number of the matrix in ``data``, for breakpoint conditions and watches.

    ``finite``: 1.0 when every number is finite, else 0.0 (also for data
    that cannot be unpacked); ``translation``/``rotation`` (degrees, in
    ``settings.order``)/``scale``: component ``index`` (0, 1, 2);
    ``determinant``.  NaN where the matrix has no such part (projective,
    non-finite, a plain array that is no transform).  Raises ValueError
    only for a bad ``name`` or ``index``.
    """
    if name not in QUANTITIES:
        raise ValueError("unknown quantity %r (one of %s)" % (name, ", ".join(QUANTITIES)))
    if name in ("translation", "rotation", "scale") and index not in (0, 1, 2):
        raise ValueError("index must be 0, 1 or 2, got %r" % (index,))
    try:
        matrix_type, data = _at_run_time(matrix_type, data)
        values = unpack(matrix_type, data)
    except ValueError:
        return 0.0 if name == "finite" else float("nan")
    if name == "finite":
        return 1.0 if all(value - value == 0.0 for value in values) else 0.0
    try:
        result = decompose_data(matrix_type, data, settings)
    except Exception:
        return float("nan")
    part = None if result is None else getattr(result, name, None)
    if part is None:
        return float("nan")
    if name == "determinant":
        return float(part)
    return float(part[index]) if index < len(part) else float("nan")


# the names of the parts every kind's reading has (children(result)), the rows aside:
# row0, row1, ...; tests/core check that each kind's children are among them
PART_NAMES = frozenset(("translation", "rotation", "scale", "quaternion", "axis", "angle",
                        "norm", "shear"))


def child_text(name: str, numbers: Any, settings: Settings = SETTINGS) -> str:
    """A child's value as text, for views that show text only: "(1, 2, 3)"."""
    unit = degree_sign(ascii_output(settings)) if name in ("rotation", "angle") else ""
    return triple(numbers, settings.precision, 0.0, unit)


def _command_reading(matrix_type, data, settings, order, layout, depth, angles):
    """(reading, layout assumed or None) of the ``matrix`` command: it reads any plain array,
    transform or not (column-major where no layout fits)."""
    asked = layout
    if layout is None:
        layout = _layout(matrix_type, unpack(matrix_type, data), settings) or "column-major"
    result = decompose_data(matrix_type, data, settings, order, layout, depth, angles)
    return result, _assumption(matrix_type, result, settings) if asked is None else None


def report_or_marker(matrix_type: MatrixType, data: Data, settings: Settings = SETTINGS,
                     order: Optional[str] = None, layout: Optional[str] = None,
                     depth: Optional[str] = None, angles: Optional[str] = None) -> str:
    """The ``matrix`` command's full report; a marker line when it cannot be made."""
    try:
        matrix_type, data = _at_run_time(matrix_type, data)
        result, assumed = _command_reading(matrix_type, data, settings, order, layout, depth,
                                           angles)
        text = result.report(settings.precision, ascii_output(settings))
        if matrix_type.rule is not None:
            text += "\n" + RECOGNISED_REPORT % matrix_type.rule
        if matrix_type.declared is not None:
            text += "\n" + CATALOG_LAYOUT_REPORT % matrix_type.declared.size
        return text + "\n" + ASSUMED_REPORT % assumed if assumed is not None else text
    except Exception as error:
        return error_marker(error)


def diff_reading(matrix_type: MatrixType, data: Data, settings: Settings = SETTINGS) -> Any:
    """(the reading, ``matrix_type``) of one value for ``matrix diff`` (a plain array
    column-major where no layout fits)."""
    return decompose_data(matrix_type, data, settings, layout=(
        None if matrix_type.layout is not None else "column-major")), matrix_type


def diff_text(readings: Sequence[Any], names: Sequence[str], settings: Settings = SETTINGS) -> str:
    """``matrix diff``'s report of the two ``diff_reading``s, saying which value was read by
    the catalog's layout (its type by name only in the debug info)."""
    (first, _), (second, _) = readings
    text = diff.diff_report(first, second, names, settings.precision, ascii_output(settings),
                            settings.order, settings.angles)
    for (_, matrix_type), name in zip(readings, names):
        if matrix_type.declared is not None:
            text += "\n  layout:      %s: %s" % (name,
                                                 CATALOG_LAYOUT_NOTE % matrix_type.declared.size)
    return text


# -- matrix EXPR --json: schema/matrix-reading.schema.json ------------------------------

_SCALARS = {"float": "float32", "double": "float64"}
_READ_KINDS = (catalog.MATRIX, catalog.QUATERNION, catalog.TRS, catalog.PLANAR, catalog.ROTATOR,
               catalog.DUAL_QUATERNION, catalog.RIGID, catalog.AXIS_ANGLE, catalog.SINE_COSINE)


def _type_part(matrix_type, type_name, result=None, assumed=None):
    """The document's ``type``: what the value is and how its numbers are stored."""
    if matrix_type is None:
        return {"name": type_name, "kind": None, "layout": None, "scalar": None,
                "read_as": None, "shape": None, "layout_assumed": False}
    layout = getattr(result, "layout", None) or matrix_type.layout
    matrix = matrix_type.kind == catalog.MATRIX
    return {"name": type_name, "kind": matrix_type.kind if matrix_type.kind in
            _READ_KINDS else None, "layout": layout if matrix else None,
            "scalar": _SCALARS.get(matrix_type.scalar), "read_as": getattr(
                result, "read_as", None) or getattr(result, "dtype", None),
            "shape": list(matrix_type.shape) if matrix and matrix_type.shape else None,
            "layout_assumed": assumed is not None}


def marker_kind(text: str) -> str:
    """The document's marker kind for a marker's or error's ``text``."""
    for words, kind in (("optimized out", "optimized-out"), ("cannot read", "unreadable"),
                        ("incomplete type", "incomplete"), ("non-finite", "non-finite")):
        if words in text:
            return kind
    return "error"


def marker_document(expression: str, text: str, kind: Optional[str] = None,
                    matrix_type: Optional[MatrixType] = None,
                    type_name: Optional[str] = None) -> Dict[str, Any]:
    """The document where there is no reading: ``text`` (a marker, or the reason) says why;
    ``kind`` (else read off the text: ``marker_kind``) is the schema's marker kind."""
    found = dict.fromkeys(document.PART_KEYS)
    found.update(schema=document.SCHEMA, expression=expression, summary=text, flags=[],
                 notes=[], type=_type_part(matrix_type, type_name),
                 marker={"kind": kind or marker_kind(text), "text": text})
    return found


def document_or_marker(matrix_type: MatrixType, data: Data, expression: str,
                       type_name: Optional[str], settings: Settings = SETTINGS, order: Optional[str] = None,
                       layout: Optional[str] = None, depth: Optional[str] = None,
                       angles: Optional[str] = None) -> Dict[str, Any]:
    """``matrix EXPR --json``'s document (a dict) of the reading the report comes from; a
    marker document when there is none.  Never raises."""
    try:
        matrix_type, data = _at_run_time(matrix_type, data)
        result, assumed = _command_reading(matrix_type, data, settings, order, layout, depth,
                                           angles)
        found = result.document(settings.precision, settings.ascii)
        if assumed is not None:
            found["summary"] += ASSUMED % assumed
            found["notes"].append(ASSUMED_REPORT.split(":", 1)[1].strip() % assumed)
        if matrix_type.declared is not None:
            found["summary"] += CATALOG_LAYOUT
            found["notes"].append("layout " + CATALOG_LAYOUT_NOTE % matrix_type.declared.size)
        found.update(schema=document.SCHEMA, expression=expression,
                     type=_type_part(matrix_type, type_name, result, assumed))
        return found
    except Exception as error:
        return marker_document(expression, error_marker(error), matrix_type=matrix_type,
                               type_name=type_name)


def value_document(expression: str, type_name: Optional[str], matrix_type: Optional[MatrixType],
                   read: Callable[[], Data], settings: Settings = SETTINGS, **options: Any) -> Dict[str, Any]:
    """The document of a value the adapter evaluated: ``matrix_type`` None (no matrix type) or
    ``read()`` raising Unreadable give a marker document.  Never raises."""
    if matrix_type is None:
        return marker_document(expression, marker("%s is no matrix type (see `matrix register`)"
                                                  % type_name), "not-a-matrix",
                               type_name=type_name)
    try:
        data = read()
    except Unreadable as error:
        return marker_document(expression, str(error), matrix_type=matrix_type,
                               type_name=type_name)
    except Exception as error:
        return marker_document(expression, error_marker(error), matrix_type=matrix_type,
                               type_name=type_name)
    return document_or_marker(matrix_type, data, expression, type_name, settings, **options)


json_text = document.text
