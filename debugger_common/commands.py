"""The ``matrix`` commands' arguments, checked once for both debuggers.

Each parser returns the checked values or raises ``UsageError``, whose
message is the one line to show.  ``help_text`` is ``help matrix``.
"""

from __future__ import annotations

import re
import shlex

from matrix_decompose.euler import angle_choice, convention
from matrix_decompose.layout import normalize_layout
from matrix_decompose.projection import normalize_depth

from .catalog import FAMILIES, newest_user_type, register_user_type
from .settings import SETTING_DOCS

TYPE_CHECKING = False  # typing for the type checker only (see catalog.model)
if TYPE_CHECKING:
    from typing import Any, Dict, List, Optional, Tuple

    from .catalog import MatrixType


class UsageError(ValueError):
    """Bad arguments to a ``matrix`` command; the message is the one line to show."""


_OPTION = re.compile(r"(?:^|\s)--(order|angles|layout|depth)(?:\s+|=)(\S+)")
# what is left of the arguments after the options: a word "--name" (or "--name=...") there is
# an option this command does not take -- in C "--name" alone is no expression
_LEFT_OPTION = re.compile(r"(?:^|\s)(--[A-Za-z][\w-]*)")
MATRIX_USAGE = ("usage: matrix EXPR [--order O] [--angles A] [--layout L] [--depth gl|d3d] "
                "[--json]")
_JSON_OPTION = re.compile(r"(?:^|\s)--json(?=\s|$)")


def parse_matrix_command(text: str) -> Tuple[str, Dict[str, Optional[str]], bool]:
    """Split ``matrix EXPR [--order O] [--angles A] [--layout L] [--depth gl|d3d] [--json]``.

    Returns (expression, {"order", "angles", "layout", "depth"}, as_json) with values
    checked.  Any other ``--option`` is an error that names it.
    """
    as_json = _JSON_OPTION.search(text) is not None
    text = _JSON_OPTION.sub(" ", text)
    options: Dict[str, Optional[str]] = {"order": None, "angles": None, "layout": None,
                                         "depth": None}
    try:
        for match in _OPTION.finditer(text):
            name, value = match.groups()
            if name == "order":
                convention(value)
                options[name] = value
            elif name == "angles":
                options[name] = angle_choice(value)
            elif name == "layout":
                options[name] = normalize_layout(value)
            else:
                options[name] = normalize_depth(value)
    except ValueError as error:
        raise UsageError(str(error)) from None
    expression = _OPTION.sub(" ", text).strip()
    left = _LEFT_OPTION.search(expression)
    if left is not None:
        word = left.group(1)
        if word[2:] in options:
            raise UsageError("option %s needs a value; %s" % (word, MATRIX_USAGE))
        raise UsageError("unknown option %s; %s" % (word, MATRIX_USAGE))
    if not expression:
        raise UsageError(MATRIX_USAGE)
    return expression, options, as_json


REGISTER_USAGE = ("usage: matrix register REGEX [--layout L] [--scalar float|double] "
                  "[--offset N] [--shape 4x4|3x4|3x3] [--stride BYTES] "
                  "[--kind matrix|basis-origin|quaternion|trs|2d] [--components xyzw|wxyz] "
                  "[--MEMBER NAME] [--override-catalog]")
# options that name members (--basis m_basis) and the kinds they belong to
_MEMBER_OPTIONS = ("basis", "origin", "w", "x", "y", "z", "translation", "rotation", "scale")


def option_value(name: str, value: str, rest: List[str], usage: str) -> str:
    """The value of option --``name``: ``value`` (from --name=value) or, without one, the next
    of the words ``rest``, taken from it."""
    if value:
        return value
    if not rest:
        raise UsageError("option --%s needs a value; %s" % (name, usage))
    return rest.pop(0)


def parse_register_command(text: str) -> Dict[str, Any]:
    """Parse ``[matrix] [register] REGEX [--layout L] [--scalar float|double] [--offset N] ...``.

    Returns the keyword arguments of ``catalog.register_user_type``; registers
    nothing.  Raises UsageError with the reason.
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
    pattern = words[0]
    # each option's text as given, else its default; None where an option without one is absent
    options: Dict[str, Any] = {"layout": "column-major", "scalar": "float", "offset": "0",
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
        offset = int(options["offset"], 0)
    except ValueError as error:
        raise UsageError(str(error)) from None
    return {"pattern": pattern, "layout": options["layout"], "scalar": options["scalar"],
            "offset": offset, "shape": shape, "kind": options["kind"], "stride": stride,
            "components": options["components"], "members": members, "overrides": overrides}


def register_command(text: str) -> MatrixType:
    """Register what ``matrix register`` ``text`` describes; the MatrixType registered.

    Raises UsageError with the reason, the catalog unchanged."""
    arguments = parse_register_command(text)
    try:
        return register_user_type(**arguments)
    except (ValueError, re.error) as error:
        raise UsageError(str(error)) from None


OVERRIDE_OPTION = "--override-catalog"


def registered_message(matrix_type: MatrixType) -> str:
    """What ``matrix register`` says it registered, ``matrix_type`` the newest (both
    debuggers)."""
    newest = newest_user_type()
    assert newest is not None  # ``matrix_type`` was registered: there is a newest
    return "registered %s: %d %s values, %s, at offset %d" % (
        newest.pattern, matrix_type.count, matrix_type.scalar, matrix_type.layout,
        matrix_type.offset)


def split_words(text: str) -> List[str]:
    """Shell-style words in which a backslash is itself (``^Hold\\w+$`` stays); quotes group."""
    lexer = shlex.shlex(text, posix=True)
    lexer.whitespace_split = True
    lexer.escape = ""
    lexer.commenters = ""
    return list(lexer)


FAMILY_USAGE = "usage: matrix disable|enable FAMILY (FAMILY: %s)" % ", ".join(FAMILIES)


def parse_family_command(text: str) -> str:
    """``FAMILY`` of ``matrix disable|enable FAMILY`` -> the family, checked; UsageError."""
    words = text.split()
    if len(words) != 1:
        raise UsageError(FAMILY_USAGE)
    if words[0] not in FAMILIES:
        raise UsageError("unknown family %r; %s" % (words[0], FAMILY_USAGE))
    return words[0]


def family_message(family: str, enabled: bool) -> str:
    """What ``matrix enable|disable FAMILY`` says it did (both debuggers)."""
    if enabled:
        return "matrix: %s enabled: its types show as transforms" % family
    return ("matrix: %s disabled: its types show as the debugger shows them "
            "(`matrix enable %s` turns it back on)" % (family, family))


DIFF_USAGE = "usage: matrix diff EXPR_A EXPR_B (quote an expression that has spaces)"


def parse_diff_command(text: str) -> Tuple[str, str]:
    """``A B`` -> (A, B); UsageError with the reason."""
    try:
        words = shlex.split(text)
    except ValueError as error:
        raise UsageError("%s (%s)" % (DIFF_USAGE, error)) from None
    if len(words) != 2:
        raise UsageError(DIFF_USAGE)
    return words[0], words[1]


def help_text(set_form: str, show_form: str) -> str:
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

matrix EXPR [--order O] [--angles A] [--layout L] [--depth gl|d3d] [--json]
    Full report of the matrix EXPR: the numbers as stored, the canonical
    4x4, translation, rotation (both Euler triples; --angles smallest or
    classic picks the one shown first), scale, quaternion, axis-angle, shear,
    determinant, residual, flags and perspective parameters.  --json prints
    the same reading as one JSON document (schema/matrix-reading.schema.json).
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
            [--layout L] [--json [--sample N]]
    Every matrix of an array, std::array, std::vector or pointer (--count N):
    counts per kind and flag, the first K of each anomaly, ranges; --list KIND
    lists every element of a kind or flag, --layout L reads plain arrays in L;
    --json prints JSON Lines: a header, every element by chunks, a summary
    (schema/matrix-scan.schema.json); --sample N: the chunks give the parts
    of every k-th element (at most N) and of every anomaly.
matrix diff EXPR_A EXPR_B
    The transform taking A to B, as B*A^-1 and A^-1*B.
matrix disable FAMILY / matrix enable FAMILY
    Show one family's types as the debugger shows them, or as transforms
    again (FAMILY: %s); `matrix EXPR` reads them either way.""" % ", ".join(FAMILIES)
