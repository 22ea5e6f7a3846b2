"""``python -m matrix_decompose``: decompose 16 numbers pasted from anywhere.

Numbers come from the arguments or, when there are none, from standard
input, in any punctuation: ``{1, 0, 0, 0, ...}`` and ``{{1,0,0,0}, ...}``
as a debugger prints them work as they are (memory order), as do GDB's
``<repeats N times>``, its ``print/r`` and LLDB's ``--raw`` of Eigen (the
base-class names are dropped), C++ literals (``1.0f``) and the Unicode
minus.  Text written as math rows -- numpy's ``array([[...]])``, Python
lists of rows ``[[...], [...]]``, Eigen's ``operator<<`` (one row per line)
-- is the matrix as rows, and is read so unless ``--layout`` is given.
Without ``--dtype``, numbers that all have at most 9 significant digits (as
GDB and LLDB print a ``float``) are read as float32 (``--report`` and
``--json`` name the dtype); reading text as rows is noted on standard error.  Prints the
summary, the full report with ``--report``, or the reading as one JSON document with ``--json``
(schema/matrix-reading.schema.json, as the debuggers' ``matrix EXPR --json``).  Malformed input
gets a one-line message and exit status 2.
"""

from __future__ import annotations

import argparse
import os
import re
import sys

from . import document
from .decomposition import decompose
from .euler import ANGLE_CHOICES
from .formatting import encodes_degree_sign, report
from .options import READING_OPTIONS

TYPE_CHECKING = False  # typing for the type checker only (see layout)
if TYPE_CHECKING:
    from typing import List, NoReturn, Optional, Sequence

_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|[-+]?(?:nan|inf(?:inity)?)\b",
                     re.IGNORECASE)
_LLDB_TYPE = re.compile(r"^\s*\([^()=]*\)", re.MULTILINE)
_LLDB_INDEX = re.compile(r"\[\d+\]\s*=")
_NAME = re.compile(r"[A-Za-z_$][\w$:<>.*&]*")
_SEPARATORS = re.compile(r"[\s,;{}\[\]()|]+")
# GDB prints a float NaN with its payload: nan(0x400000), -nan(0x8000000000000)
_GDB_NAN = re.compile(r"\b(nan)\(0x[0-9a-f]+\)", re.IGNORECASE)
_VALUE_OPTIONS = ("--layout", "--order", "--angles", "--dtype", "--depth", "--precision")
# GDB: "0 <repeats 16 times>"
_REPEATS = re.compile(r"(\S+?)\s*<repeats (\d+) times>")
# a template argument list or base-class name: "<Eigen::PlainObjectBase<...> >", no numbers
_ANGLE_GROUP = re.compile(r"<[A-Za-z_:][^<>]*>")
_MATH_ROWS = re.compile(r"array\(\s*\[\s*\[|^\s*\[\s*\[")
_SIGNIFICANT = re.compile(r"[1-9](?:[\d.]*[1-9])?")


def _expand_repeats(match):
    value = match.group(1).rstrip(",")
    return " ".join([value] * min(int(match.group(2)), 17))


def _drop_type_names(text):
    """Remove balanced <...> groups (template arguments, GDB's base-class names)."""
    while True:
        shorter = _ANGLE_GROUP.sub(" ", text)
        if shorter == text:
            return text
        text = shorter


def _number(token):
    """``token`` as a float, or None; C++ literal suffixes (1.0f, 2.5e-3F) are allowed."""
    if _NUMBER.fullmatch(token):
        return float(token)
    if token[-1] in "fF" and _NUMBER.fullmatch(token[:-1]):
        return float(token[:-1])
    return None


def _tokens(text):
    # LLDB's "(float[16]) m = ([0] = 1, ...)": drop the type and the element indices
    text = text.replace("\N{MINUS SIGN}", "-")
    text = _drop_type_names(_REPEATS.sub(_expand_repeats, text))
    text = _LLDB_INDEX.sub(" ", _LLDB_TYPE.sub(" ", _GDB_NAN.sub(r"\1", text)))
    for token in _SEPARATORS.split(text):
        # "x = 1.5" as GDB prints glm's unions: keep the number, drop the name
        token = token.split("=")[-1] if "=" in token else token
        if token:
            yield token


def parse_numbers(text: str) -> List[float]:
    """The numbers in ``text``; raise ValueError naming the first thing that is not one."""
    return _parse(text)[0]


def _parse(text):
    """(numbers, every token has at most 9 significant digits)."""
    numbers = []
    short = True
    for token in _tokens(text):
        value = _number(token)
        if value is None:
            if _NAME.fullmatch(token):
                continue  # "$1", a member name such as x, r, s, a type such as glm::mat4
            raise ValueError("not a number: %r" % token)
        if short:
            mantissa = token.lstrip("+-").split("e")[0].split("E")[0]
            digits = _SIGNIFICANT.search(mantissa)
            short = digits is None or len(digits.group().replace(".", "")) <= 9
        numbers.append(value)
    if len(numbers) == 48 and all(repr(numbers[i]) == repr(numbers[i + 1]) == repr(numbers[i + 2])
                                  for i in range(0, 48, 3)):  # repr: a NaN is its own twin
        # GDB's raw glm: every number three times, as the union members x, r, s
        numbers = numbers[::3]
    return numbers, short


def written_as_rows(text: str) -> bool:
    """True for numpy's array([[...]]), a Python list of rows, or Eigen's operator<< (rows of
    numbers one per line, nothing else): text that shows the matrix as rows, not memory."""
    if _MATH_ROWS.search(text):
        return True
    lines = [line.split() for line in text.strip().splitlines() if line.strip()]
    return len(lines) in (3, 4) and all(len(words) == len(lines) for words in lines) and \
        all(_NUMBER.fullmatch(word) for words in lines for word in words)


def _as_float32(numbers):
    import struct
    try:
        return list(struct.unpack("%df" % len(numbers), struct.pack("%df" % len(numbers),
                                                                   *numbers)))
    except (OverflowError, struct.error):
        return None


def _is_numbers(word):
    try:
        return bool(parse_numbers(word))
    except ValueError:
        return False


class _OneLineErrorParser(argparse.ArgumentParser):
    """Bad options get the same one line and exit status 2 as bad numbers."""

    def error(self, message: str) -> NoReturn:
        print("matrix_decompose: %s" % message, file=sys.stderr)
        sys.exit(2)


def main(argv: Optional[Sequence[str]] = None) -> int:
    parser = _parser()
    options, words = _split_words(sys.argv[1:] if argv is None else argv)
    args, extra = parser.parse_known_args(options)
    args.numbers = words + args.numbers
    if extra:
        print("matrix_decompose: unknown option %s" % extra[0], file=sys.stderr)
        return 2
    if not 1 <= args.precision <= 17:
        print("matrix_decompose: --precision must be 1 to 17, not %d" % args.precision,
              file=sys.stderr)
        return 2
    asked_ascii = args.ascii  # JSON is ASCII anyway: its ° is \u00b0 unless --ascii is given
    args.ascii = args.ascii or not _can_encode_degree(sys.stdout)
    notes: List[str] = []
    try:
        text = " ".join(args.numbers) if args.numbers else _read_stdin()
        result = _decomposed(text, args, notes)
    except ValueError as error:
        print("matrix_decompose: %s" % error, file=sys.stderr)
        return 2
    for note in notes:
        print("matrix_decompose: note: %s" % note, file=sys.stderr)
    if args.json:
        print(document.text(document.standalone_document(result, " ".join(text.split()),
                                                         args.precision, asked_ascii)))
    elif args.report:
        print(report(result, args.precision, args.ascii))
    else:
        print(result.summary(args.precision, args.ascii))
    return 0


def _parser():
    parser = _OneLineErrorParser(
        prog="python -m matrix_decompose",
        description="Show a 4x4 transform as translation, rotation (degrees) and scale.")
    parser.add_argument("numbers", nargs="*", help="16 numbers in memory order (else stdin)")
    parser.add_argument("--layout", default=None,
                        help="column-major (default: glm, OpenGL, Eigen, Direct3D memory) "
                             "or row-major; math rows (numpy, Eigen <<, lists of rows) "
                             "are read as rows")
    parser.add_argument("--order", default="xyz", help=READING_OPTIONS["order"][1])
    parser.add_argument("--angles", default="smallest", choices=ANGLE_CHOICES,
                        help=READING_OPTIONS["angles"][1])
    parser.add_argument("--dtype", default=None, choices=("float32", "float64"),
                        help="float32 when the numbers came from float32 memory (default: "
                             "float32 when every number has at most 9 significant digits)")
    parser.add_argument("--depth", default="gl", help=READING_OPTIONS["depth"][1])
    parser.add_argument("--precision", type=int, default=6, help=READING_OPTIONS["precision"][1])
    parser.add_argument("--ascii", action="store_true", help=READING_OPTIONS["ascii"][1])
    output = parser.add_mutually_exclusive_group()
    output.add_argument("--json", action="store_true",
                        help="print the reading as one JSON document "
                             "(schema/matrix-reading.schema.json)")
    output.add_argument("--report", action="store_true", help="print the full report")
    return parser


def _split_words(arguments):
    """(options, words): words of a pasted matrix such as "-0.5", "-1," or "-nan(0x400000)"
    stay numbers, in their order, not options; an option's own value ("--precision 3")
    stays the option's."""
    options, words = [], []
    for word in arguments:
        if options and options[-1] in _VALUE_OPTIONS:
            options.append(word)
        elif word.startswith("-") and not _is_numbers(word):
            options.append(word)
        else:
            words.append(word)
    return options, words


def _decomposed(text, args, notes):
    """The Decomposition of the numbers in ``text`` as ``args`` say; ``notes`` gets what was
    assumed (rows as written).  ValueError says what is wrong with the input."""
    numbers, short = _parse(text)
    if len(numbers) not in (16, 12, 9):
        raise ValueError("expected 16 numbers (or 12 or 9), got %d" % len(numbers))
    layout = args.layout
    if layout is None:
        layout = "column-major"
        if written_as_rows(text):
            layout = "row-major"
            notes.append("read as rows, as written (numpy, Eigen or a list of rows); "
                         "--layout column-major reads them as memory")
    dtype = args.dtype
    if dtype is None:
        dtype = "float64"
        rounded = _as_float32(numbers) if short else None
        if rounded is not None:
            dtype, numbers = "float32", rounded  # the report's first line says float32
    # pasted numbers have no type, so "auto" (the type's family) is OpenGL's range
    depth = "gl" if args.depth == "auto" else args.depth
    return decompose(numbers, layout=layout, order=args.order, dtype=dtype, depth=depth,
                     angles=args.angles)


# A matrix pasted from a debugger is a few kilobytes; more is refused before it is all read.
STDIN_LIMIT = 1 << 20


def _read_stdin():
    """Standard input as text, whatever its bytes (a bad byte is reported as "not a number")."""
    stream = getattr(sys.stdin, "buffer", None)
    if stream is None:  # a text stream put in place of stdin
        data = sys.stdin.read(STDIN_LIMIT + 1)
    else:
        data = stream.read(STDIN_LIMIT + 1).decode("utf-8", "replace")
    if len(data) > STDIN_LIMIT:
        raise InputTooLarge("input larger than %d bytes: not a matrix" % STDIN_LIMIT)
    return data


class InputTooLarge(ValueError):
    pass


def _can_encode_degree(stream):
    encoding = getattr(stream, "encoding", None)
    # a str buffer (io.StringIO) holds any text
    return not encoding or encodes_degree_sign(encoding)


def run(argv: Optional[Sequence[str]] = None) -> int:
    """main() as the command runs it: a one-line message instead of any traceback.

    A closed output pipe (``... | head -1``) ends it quietly with status 1.
    """
    try:
        status = main(argv)
        sys.stdout.flush()
        return status
    except InputTooLarge as error:
        print("matrix_decompose: %s" % error, file=sys.stderr)
        return 2
    except BrokenPipeError:
        # further writes (at exit) to the closed pipe must not raise again
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 1
    except KeyboardInterrupt:
        return 130
    except Exception as error:  # never a traceback: say what went wrong, in one line
        print("matrix_decompose: internal error: %s: %s" % (type(error).__name__, error),
              file=sys.stderr)
        return 1
