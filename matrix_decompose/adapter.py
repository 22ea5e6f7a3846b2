"""What the debugger adapters call: bytes in, strings and numbers out.

The GDB printers and LLDB formatters find a value's type and bytes; all
else -- unpacking, deciding whether a plain array is a transform, the
summary, the children, the ``matrix`` command's arguments and report, the
user registrations, the error markers -- is here, once.  Nothing here
raises into a debugger: the ``*_or_marker`` functions return a one-line
``<matrix: ...>`` marker instead.
"""

import math
import os
import re
import shlex
import stat
import struct
import sys
import traceback

from . import catalog
from .catalog import array_layout, register_user_type
from .decomposition import Decomposition, decompose
from .planar import decompose_planar
from .quaternion import read_quaternion, read_rotator, read_trs
from .formatting import degree_sign, display_tolerances, report, summary, triple
from .layout import normalize_layout
from .projection import normalize_depth
from .settings import SETTING_DOCS, SETTINGS

REGISTRATIONS_FILE = ".matrix-types"
REGISTRATIONS_ENV = "MATRIX_TYPES_FILE"


# Whether the debugger's output can carry the degree sign; the adapters say
# so (GDB's host charset, LLDB's locale).  Where it cannot, summaries write
# "deg" as `ascii on` does, instead of failing to encode the whole value.
_degree_encodable = [True]


def set_output_encoding(*encodings):
    """Tell the core the output's charsets; return whether all can encode the degree sign."""
    encodable = bool(encodings)
    for encoding in encodings:
        try:
            degree_sign(False).encode(encoding)
        except (LookupError, UnicodeError, TypeError, ValueError):
            encodable = False
    _degree_encodable[0] = encodable
    return encodable


def ascii_output(settings=SETTINGS):
    """True when summaries must write "deg": `ascii on`, or an output that cannot encode it."""
    return settings.ascii or not _degree_encodable[0]


def marker(message):
    """The one-line marker shown in place of a summary."""
    return "<matrix: %s>" % message


def error_text(error):
    """What an exception says, or its class's name when it says nothing."""
    return str(error) or type(error).__name__


def error_marker(error, settings=SETTINGS):
    """The marker for an exception caught at a debugger boundary.

    With the ``debug`` setting on, the exception's traceback goes to stderr
    too: silence for users, a trail for us.
    """
    if settings.debug:
        try:
            sys.stderr.write("matrix debug: " + "".join(traceback.format_exception(
                type(error), error, error.__traceback__)))
        except Exception:  # noqa: BLE001 -- the trail must not cost the marker
            pass
    return marker(error_text(error))


def unreadable(byte_count, address):
    return marker("cannot read %d bytes at %s" % (byte_count, _hex(address)))


def _hex(address):
    try:
        return "0x%x" % int(address)
    except (TypeError, ValueError):
        return str(address)


def unpack(matrix_type, data):
    """The numbers of ``matrix_type`` in ``data`` (bytes from the start of the value).

    Scattered elements (strides, members) come from one unpack of the whole
    range they span, then picked in the kind's order.
    """
    try:
        layout, end, picks = _unpackers[matrix_type]
    except KeyError:
        if matrix_type.kind == catalog.INCOMPLETE:
            raise ValueError(INCOMPLETE_MESSAGE) from None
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


_unpackers = {}  # MatrixType -> (struct.Struct, bytes needed, indices picked or None)


def size_problem(size, matrix_type):
    """"68 bytes where 128 are needed" if ``size`` bytes can't hold ``matrix_type``; else None."""
    needed = matrix_type.bytes_needed
    return "%d bytes where %d are needed" % (size, needed) if size < needed else None


def _layout(matrix_type, values, settings):
    """The type's layout; for a plain array, the one its numbers fit (None: no transform)."""
    if matrix_type.layout is not None:
        return matrix_type.layout
    return array_layout(values, settings.arrays)


def is_transform(matrix_type, data, settings=SETTINGS):
    """False for a plain array whose numbers form no transform (it keeps the debugger's output)."""
    return _layout(matrix_type, unpack(matrix_type, data), settings) is not None


def decompose_data(matrix_type, data, settings=SETTINGS, order=None, layout=None, depth=None):
    """The reading of the transform in ``data``, or None for an array that is no transform.

    A Decomposition for matrices; a QuaternionReading, PlanarDecomposition or
    RotatorReading for the other kinds.  ``depth`` (else the setting) "auto"
    is the family's own (catalog.DEFAULT_DEPTH).
    """
    values = unpack(matrix_type, data)
    kind = matrix_type.kind
    if kind != catalog.MATRIX:
        return _read_kind(kind, values, order or settings.order, matrix_type.dtype)
    layout = layout or _layout(matrix_type, values, settings)
    if layout is None:
        return None
    depth = depth or settings.depth
    if depth == "auto":
        depth = matrix_type.depth
    return decompose(values, layout=layout, order=order or settings.order,
                     dtype=matrix_type.dtype, depth=depth)


def _read_kind(kind, values, order, dtype):
    if kind == catalog.QUATERNION:
        return read_quaternion(values, order, dtype)
    if kind == catalog.TRS:
        return read_trs(values, order, dtype)
    if kind == catalog.PLANAR:
        return decompose_planar(values, dtype)
    if kind == catalog.ROTATOR:
        return read_rotator(values, dtype)
    raise ValueError(INCOMPLETE_MESSAGE if kind == catalog.INCOMPLETE else
                     "unknown kind %r" % (kind,))


INCOMPLETE_MESSAGE = "incomplete type: build with -fstandalone-debug"


def _summary(result, settings):
    if type(result) is Decomposition:
        return summary(result, settings.precision, ascii_output(settings))
    return result.summary(settings.precision, ascii_output(settings))


def summary_or_marker(matrix_type, data, settings=SETTINGS):
    """The summary line for ``data``; None for an array that is no transform; never raises."""
    return summary_and_children(matrix_type, data, settings, with_children=False)[0]


def children(result):
    """[(name, numbers)] shown when a matrix is expanded: its parts, then the rows of M.

    ``rotation`` is in degrees in the result's order, ``quaternion`` is
    (w, x, y, z); rows are the canonical matrix's rows (column vectors), as
    stored.  In the parts, rounding noise is cleaned as in the summary: what
    the summary prints as 0 is 0.0 (never -0.0), and a float64 part within a
    few units of roundoff of a shorter decimal is that decimal (10, not
    10.000000000000002).  Float32 parts need no more: a debugger shows them
    as float32, which rounds 1.9999999730 to 2.  Projective and non-finite
    matrices have only their rows.
    """
    if type(result) is not Decomposition:
        return _kind_children(result)
    found = []
    if result.is_affine:
        zero_translation, zero_scale, zero_angle = display_tolerances(result)
        noise = 0.0 if result.dtype == "float32" else 8.0 * result.precision.roundoff
        if result.shape != (3, 3):
            found.append(("translation", _cleaned(result.translation, zero_translation, noise)))
        found += [("rotation", _cleaned(result.rotation, zero_angle, noise)),
                  ("scale", _cleaned(result.scale, zero_scale, noise)),
                  ("quaternion", _cleaned(result.quaternion, result.precision.tolerance, noise))]
    found += [("row%d" % index, row) for index, row in enumerate(result.matrix)]
    return found


def _kind_children(result):
    """The parts of a quaternion, TRS struct, rotator or 2D transform."""
    kind = type(result).__name__
    if kind == "RotatorReading":
        return [("rotation", result.values)]
    if kind == "PlanarDecomposition":
        found = []
        if result.is_affine:
            found = [("translation", result.translation), ("rotation", result.rotation),
                     ("scale", result.scale), ("shear", result.shear)]
        return found + [("row%d" % index, row) for index, row in enumerate(result.matrix)]
    found = []
    if result.translation is not None:
        found.append(("translation", result.translation))
    if result.quaternion is not None:
        # angles come through trigonometry: clean them to the data's precision, as the
        # summary does (LLDB shows float32 children with nine digits: 9.99999809)
        zero_angle, noise = math.degrees(result.precision.tolerance), 16 * result.precision.roundoff
        axis, angle = result.axis_angle
        found += [("rotation", _cleaned(result.rotation, zero_angle, noise)),
                  ("quaternion", result.quaternion), ("axis", axis),
                  ("angle", _cleaned((angle,), zero_angle, noise))]
    if result.scale is not None:
        found.append(("scale", result.scale))
    if result.norm is not None:
        found.append(("norm", (result.norm,)))
    return found


def _cleaned(values, zero_below, noise):
    cleaned = []
    for value in values:
        if -zero_below <= value <= zero_below:
            value = 0.0
        elif noise:
            for digits in range(1, 17):
                shorter = float("%.*g" % (digits, value))
                if abs(shorter - value) <= noise * abs(value):
                    value = shorter
                    break
        cleaned.append(value)
    return tuple(cleaned)


def summary_and_children(matrix_type, data, settings=SETTINGS, with_children=True):
    """(summary, children(result)) from one decomposition, for views that expand a value.

    (None, []) for an array that is no transform; (marker, []) when the
    data cannot be taken apart; no children unless ``with_children``.  Never raises.
    """
    try:
        result = decompose_data(matrix_type, data, settings)
        if result is None:
            return None, []
        return (_summary(result, settings), children(result) if with_children else [])
    except Exception as error:  # the debugger must never see a traceback
        return error_marker(error), []


QUANTITIES = ("finite", "translation", "rotation", "scale", "determinant")


def quantity(matrix_type, data, name, index=0, settings=SETTINGS):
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


def child_text(name, numbers, settings=SETTINGS):
    """A child's value as text, for views that show text only: "(1, 2, 3)"."""
    unit = degree_sign(ascii_output(settings)) if name in ("rotation", "angle") else ""
    return triple(numbers, settings.precision, 0.0, unit)


class UsageError(ValueError):
    """Bad arguments to a ``matrix`` command; the message is the one line to show."""


_OPTION = re.compile(r"(?:^|\s)--(order|layout|depth)(?:\s+|=)(\S+)")


def parse_matrix_command(text):
    """Split ``matrix EXPR [--order O] [--layout L] [--depth gl|d3d]`` arguments.

    Returns (expression, {"order", "layout", "depth"}) with values checked.
    """
    options = {"order": None, "layout": None, "depth": None}
    try:
        for match in _OPTION.finditer(text):
            name, value = match.groups()
            if name == "order":
                from .euler import convention
                convention(value)
                options[name] = value
            elif name == "layout":
                options[name] = normalize_layout(value)
            else:
                options[name] = normalize_depth(value)
    except ValueError as error:
        raise UsageError(str(error)) from None
    expression = _OPTION.sub(" ", text).strip()
    if not expression:
        raise UsageError("usage: matrix EXPR [--order O] [--layout L] [--depth gl|d3d]")
    if expression.startswith("--"):
        raise UsageError("unknown option %s" % expression.split()[0])
    return expression, options


def report_or_marker(matrix_type, data, settings=SETTINGS, order=None, layout=None, depth=None):
    """The ``matrix`` command's full report; a marker line when it cannot be made."""
    try:
        if layout is None:
            # the command reports any plain array, transform or not
            layout = _layout(matrix_type, unpack(matrix_type, data), settings) or "column-major"
        result = decompose_data(matrix_type, data, settings, order, layout, depth)
        if type(result) is not Decomposition:
            return result.report(settings.precision, ascii_output(settings))
        return report(result, settings.precision, ascii_output(settings))
    except Exception as error:
        return error_marker(error)


REGISTER_USAGE = ("usage: matrix register REGEX [--layout L] [--scalar float|double] "
                  "[--offset N] [--shape 4x4|3x4|3x3] [--stride BYTES] "
                  "[--kind matrix|basis-origin|quaternion|trs|2d] [--components xyzw|wxyz] "
                  "[--MEMBER NAME] [--override-catalog]")
# options that name members (--basis m_basis) and the kinds they belong to
_MEMBER_OPTIONS = ("basis", "origin", "w", "x", "y", "z", "translation", "rotation", "scale")


def option_value(name, value, rest, usage):
    """The value of option --``name``: ``value`` (from --name=value) or, without one, the next
    of the words ``rest``, taken from it."""
    if value:
        return value
    if not rest:
        raise UsageError("option --%s needs a value; %s" % (name, usage))
    return rest.pop(0)


def parse_register_command(text):
    """Parse ``REGEX [--layout L] [--scalar float|double] [--offset N]``; register it.

    Returns the MatrixType registered; raises UsageError with the reason.
    """
    try:
        words = split_words(text)
    except ValueError as error:
        raise UsageError("%s (%s)" % (REGISTER_USAGE, error)) from None
    overrides = OVERRIDE_OPTION in words[1:]
    words = [word for word in words if word != OVERRIDE_OPTION] if overrides else words
    if words and words[0] == "matrix":
        words = words[1:]
    if words and words[0] == "register":
        words = words[1:]
    if not words:
        raise UsageError(REGISTER_USAGE)
    pattern, options = words[0], {"layout": "column-major", "scalar": "float", "offset": "0",
                                  "shape": "4x4", "stride": None, "kind": "matrix",
                                  "components": "xyzw"}
    options.update((name, None) for name in _MEMBER_OPTIONS)
    rest = words[1:]
    while rest:
        word = rest.pop(0)
        name, _, value = word[2:].partition("=") if word.startswith("--") else ("", "", "")
        if name not in options:
            raise UsageError("unknown option %r; %s" % (word, REGISTER_USAGE))
        options[name] = option_value(name, value, rest, REGISTER_USAGE)
    try:
        shape = tuple(int(side) for side in options["shape"].lower().split("x"))
        members = {name: options[name] for name in _MEMBER_OPTIONS if options[name] is not None}
        stride = None if options["stride"] is None else int(options["stride"], 0)
        return register_user_type(pattern, options["layout"], options["scalar"],
                                  int(options["offset"], 0), shape, options["kind"], stride,
                                  options["components"], members, overrides)
    except (ValueError, re.error) as error:
        raise UsageError(str(error)) from None


OVERRIDE_OPTION = "--override-catalog"


def split_words(text):
    """Shell-style words in which a backslash is itself (``^Hold\\w+$`` stays); quotes group."""
    lexer = shlex.shlex(text, posix=True)
    lexer.whitespace_split = True
    lexer.escape = ""
    lexer.commenters = ""
    return list(lexer)


REGISTRATIONS_MAX_BYTES = 1 << 20


def read_registrations_file(path):
    """(lines as bytes, None), or (None, the one line saying why not), or (None, None): no file.

    Only a regular file of at most REGISTRATIONS_MAX_BYTES is read (a
    symlink to /dev/zero or /dev/stdin is refused, never read); opening
    does not block on a FIFO.
    """
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0)
    try:
        descriptor = os.open(path, flags)
    except FileNotFoundError:
        if os.path.lexists(path):
            return None, "%s: a dangling symlink, not read" % path
        return None, None
    except OSError as error:
        return None, "%s: cannot read: %s" % (path, error.strerror or error)
    try:
        if not stat.S_ISREG(os.fstat(descriptor).st_mode):
            return None, "%s: not a regular file, not read" % path
        chunks, size = [], 0
        while size <= REGISTRATIONS_MAX_BYTES:
            chunk = os.read(descriptor, REGISTRATIONS_MAX_BYTES + 1 - size)
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        if size > REGISTRATIONS_MAX_BYTES:
            return None, "%s: larger than %d bytes, not read" % (path, REGISTRATIONS_MAX_BYTES)
        return b"".join(chunks).split(b"\n"), None
    except OSError as error:
        return None, "%s: cannot read: %s" % (path, error.strerror or error)
    finally:
        os.close(descriptor)


def load_registrations(path=None, trusted=None, check=None):
    """Register every line of the registrations file, if there is one.

    ``path``, or $MATRIX_TYPES_FILE, is a file the user named: trusted.
    Otherwise .matrix-types in the current directory is read only when
    ``trusted(directory)`` returns None; what it returns instead (how to
    trust the directory) is reported.  Lines are ``[matrix] register REGEX
    [options]``; ``#`` starts a comment.  A bad line (not UTF-8, a refused
    registration) is reported as ``FILE:N: reason`` and the others are kept.
    Returns (registered count, [error lines]); never raises.
    """
    explicit = path or os.environ.get(REGISTRATIONS_ENV)
    path = explicit or os.path.join(os.getcwd(), REGISTRATIONS_FILE)
    if not explicit:
        if not os.path.lexists(path):
            return 0, []
        try:
            refusal = trusted(os.path.dirname(os.path.abspath(path))) if trusted else \
                "no trust check is available; name it with %s or `matrix load FILE`" % \
                REGISTRATIONS_ENV
        except Exception as error:  # a failing check trusts nothing
            refusal = error_text(error)
        if refusal:
            return 0, ["%s: not loaded: %s" % (path, refusal)]
    lines, error = read_registrations_file(path)
    if lines is None:
        if error is None and explicit:
            error = "%s: no such file" % path
        return 0, [error] if error else []
    count, errors = 0, []
    for number_, raw in enumerate(lines, 1):
        try:
            text = raw.decode("utf-8").strip()
        except UnicodeDecodeError as problem:
            errors.append("%s:%d: not UTF-8 (byte 0x%02x at column %d), line skipped"
                          % (path, number_, raw[problem.start], problem.start + 1))
            continue
        if not text or text.startswith("#"):
            continue
        try:
            matrix_type = parse_register_command(text)
            if check is not None:
                check(matrix_type)
            count += 1
        except UsageError as problem:
            errors.append("%s:%d: %s" % (path, number_, problem))
    return count, errors


def help_text(set_form, show_form):
    """The ``help matrix`` text, with each debugger's way of writing set and show.

    ``set_form`` and ``show_form`` are e.g. "set matrix %s VALUE" and "show matrix %s".
    """
    lines = [_HELP_COMMANDS, "Settings (%s; %s):" % (set_form % "NAME", show_form % "NAME")]
    for name, (default, doc) in SETTING_DOCS.items():
        shown = ("on" if default else "off") if isinstance(default, bool) else default
        lines.append("  %-10s %s Default: %s." % (name, doc, shown))
    return "\n".join(lines)


_HELP_COMMANDS = """\
Show 4x4 transforms as translation, rotation in degrees and scale.

matrix EXPR [--order O] [--layout L] [--depth gl|d3d]
    Full report of the matrix EXPR: the numbers as stored, the canonical
    4x4, translation, rotation, scale, quaternion, axis-angle, shear,
    determinant, residual, flags and perspective parameters.
matrix register REGEX [--layout column-major|row-major] [--scalar float|double] [--offset N]
                [--shape 4x4|3x4|3x3] [--stride BYTES] [--components xyzw|wxyz]
                [--kind matrix|basis-origin|quaternion|trs|2d] [--MEMBER NAME]
                [--override-catalog]
    Show every type whose whole name REGEX matches (^...$ is added where
    missing; quote it when it has spaces) as a matrix of 16 scalars starting
    N bytes into the value -- or as the shape, stride and kind given; members
    by name: --w/--x/--y/--z (quaternion), --basis/--origin,
    --translation/--rotation/--scale (trs).  A catalog type keeps its
    reading unless --override-catalog.
matrix load FILE
    Read such lines from FILE.  A file .matrix-types in the current
    directory is read when the printers load if the debugger trusts the
    directory (GDB: auto-load safe-path; LLDB: target.load-cwd-lldbinit), as is
    the file named by $MATRIX_TYPES_FILE.
matrix scan EXPR [--field MEMBER] [--count N] [--list KIND] [--limit K]
    Every matrix of an array, std::array, std::vector or pointer (--count N):
    counts per kind and flag, the first K of each anomaly, ranges; --list KIND
    lists every element of a kind or flag, --layout L reads plain arrays in L.
matrix diff EXPR_A EXPR_B
    The transform taking A to B, as B*A^-1 and A^-1*B."""
