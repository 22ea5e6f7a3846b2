"""The catalog of matrix types: which type names hold a transform, and where.

Debugger-neutral: both the GDB printers and the LLDB formatters ask it about
a type *name* (unqualified, typedefs stripped) and get back a MatrixType --
family, scalar type, shape, memory layout and byte offset of the scalars --
or None.  Row-vector libraries (Direct3D, DirectXMath, Unreal) store their
matrices row by row, which is the memory image of our ``column-major``
layout (translation at indices 12, 13, 14).

Families name the sub-printers a user can disable: glm, eigen, directx,
unreal, qt, arrays, user.  Lookups are cached by name, so asking about every
value a debugger prints stays a dictionary hit.
"""

import itertools
import re
import warnings
from collections import namedtuple

from .layout import COLUMN_MAJOR, ROW_MAJOR, normalize_layout

FAMILIES = ("glm", "eigen", "directx", "unreal", "qt", "arrays", "user")
SCALAR_SIZES = {"float": 4, "double": 8}
SHAPE_COUNTS = {(4, 4): 16, (3, 4): 12, (3, 3): 9}


class MatrixType(namedtuple("MatrixType", "family scalar shape layout offset")):
    """Where a matrix's numbers are: ``layout`` None means "decide from the numbers" (arrays)."""

    __slots__ = ()

    @property
    def count(self):
        return SHAPE_COUNTS[self.shape]

    @property
    def byte_size(self):
        return self.count * SCALAR_SIZES[self.scalar]

    @property
    def struct_format(self):
        return "=%d%s" % (self.count, "f" if self.scalar == "float" else "d")

    @property
    def dtype(self):
        return "float32" if self.scalar == "float" else "float64"


def _scalar(argument):
    argument = argument.strip()
    if argument == "float":
        return "float"
    if argument == "double":
        return "double"
    return None


def _template_arguments(name):
    """Top-level template arguments of ``name`` ("a<b, c<d>>" -> ["b", "c<d>"])."""
    start = name.find("<")
    if start < 0 or not name.endswith(">"):
        return []
    arguments, depth, current = [], 0, []
    for char in name[start + 1:-1]:
        if char in "<(":
            depth += 1
        elif char in ">)":
            depth -= 1
        if char == "," and depth == 0:
            arguments.append("".join(current).strip())
            current = []
        else:
            current.append(char)
    arguments.append("".join(current).strip())
    return arguments


def _integer(argument):
    """An integral template argument as GDB or LLDB spell it: "4", "(Eigen::X)2", "4U"."""
    match = re.search(r"(-?\d+)[uUlL]*\s*$", argument)
    return int(match.group(1)) if match else None


def _glm_mat(arguments, size):
    if len(arguments) < 3:
        return None
    columns, rows, scalar = _integer(arguments[0]), _integer(arguments[1]), _scalar(arguments[2])
    if scalar is None or (columns, rows) not in ((4, 4), (3, 3)):
        return None
    return MatrixType("glm", scalar, (rows, columns), COLUMN_MAJOR, 0)


def _glm_tmat(shape):
    def classify(arguments, size):
        scalar = _scalar(arguments[0]) if arguments else None
        return MatrixType("glm", scalar, shape, COLUMN_MAJOR, 0) if scalar else None
    return classify


def _eigen_matrix(arguments, size):
    if len(arguments) < 3:
        return None
    scalar, rows, columns = _scalar(arguments[0]), _integer(arguments[1]), _integer(arguments[2])
    options = _integer(arguments[3]) if len(arguments) > 3 else 0
    if scalar is None or (rows, columns) not in ((4, 4), (3, 3)) or options is None:
        return None
    return MatrixType("eigen", scalar, (rows, columns), ROW_MAJOR if options & 1 else COLUMN_MAJOR,
                      0)


_EIGEN_AFFINE_COMPACT = 0x12


def _eigen_transform(arguments, size):
    if len(arguments) < 3:
        return None
    scalar, dimension, mode = _scalar(arguments[0]), _integer(arguments[1]), _integer(arguments[2])
    options = _integer(arguments[3]) if len(arguments) > 3 else 0
    if scalar is None or dimension != 3 or mode is None or options is None:
        return None
    shape = (3, 4) if mode == _EIGEN_AFFINE_COMPACT else (4, 4)
    return MatrixType("eigen", scalar, shape, ROW_MAJOR if options & 1 else COLUMN_MAJOR, 0)


def _fixed(family, scalar, shape=(4, 4)):
    def classify(arguments, size):
        return MatrixType(family, scalar, shape, COLUMN_MAJOR, 0)
    return classify


def _sized(family):
    """A type whose scalar is told by its size (Unreal's FMatrix: float in UE4, double in UE5)."""
    def classify(arguments, size):
        scalar = "double" if size == 128 else "float"
        return MatrixType(family, scalar, (4, 4), COLUMN_MAJOR, 0)
    return classify


def _unreal_tmatrix(arguments, size):
    scalar = _scalar(arguments[0]) if arguments else None
    return MatrixType("unreal", scalar, (4, 4), COLUMN_MAJOR, 0) if scalar else None


# base name (before any "<") -> classifier(template arguments, byte size)
BUILTIN = {
    "glm::mat": _glm_mat,
    "glm::tmat4x4": _glm_tmat((4, 4)),
    "glm::tmat3x3": _glm_tmat((3, 3)),
    "glm::detail::tmat4x4": _glm_tmat((4, 4)),
    "glm::detail::tmat3x3": _glm_tmat((3, 3)),
    "Eigen::Matrix": _eigen_matrix,
    "Eigen::Transform": _eigen_transform,
    "D3DMATRIX": _fixed("directx", "float"),
    "_D3DMATRIX": _fixed("directx", "float"),
    "D3DXMATRIX": _fixed("directx", "float"),
    "D3DXMATRIXA16": _fixed("directx", "float"),
    "DirectX::XMFLOAT4X4": _fixed("directx", "float"),
    "DirectX::XMFLOAT4X4A": _fixed("directx", "float"),
    "DirectX::XMMATRIX": _fixed("directx", "float"),
    "XMFLOAT4X4": _fixed("directx", "float"),
    "XMMATRIX": _fixed("directx", "float"),
    "FMatrix": _sized("unreal"),
    "FMatrix44f": _fixed("unreal", "float"),
    "FMatrix44d": _fixed("unreal", "double"),
    "UE::Math::TMatrix": _unreal_tmatrix,
    "QMatrix4x4": _fixed("qt", "float"),
}

# anchored regular expressions on the whole name that match every name
# BUILTIN knows; LLDB registers its formatters with these
BUILTIN_PATTERNS = tuple("^" + re.escape(base) + "(<.+>)?$" for base in BUILTIN)


class UserType(namedtuple("UserType", "pattern regex matrix_type overrides serial")):
    """A registration: ``pattern`` anchored; ``overrides`` lets it shadow a catalog type;
    ``serial`` orders registrations (the newest match wins)."""

    __slots__ = ()


# Dicts, so that registering is O(1).  A pattern that is one plain name ("^MyMatrix$") is
# found by name; only the others are matched one by one.
_user_types = {}  # anchored pattern -> UserType, oldest first
_by_name = {}  # type name -> [UserType] of the plain-name patterns for it, oldest first
_by_regex = {}  # anchored pattern -> UserType, the other patterns, oldest first
_serials = itertools.count()
_cache = {}

# A user pattern runs once per type name (the result is cached), on names up to this long:
# with the limits check_pattern puts on a pattern, that bounds its cost.
USER_NAME_LIMIT = 4096
PATTERN_LIMIT = 1000


def base_name(name):
    """The name before its template arguments: "glm::mat<4, 4, float, ...>" -> "glm::mat"."""
    cut = name.find("<")
    return name if cut < 0 else name[:cut]


def classify(name, size=None):
    """Return the MatrixType for a type ``name`` (unqualified, typedefs stripped), or None.

    ``size`` is the type's size in bytes where known; it settles types whose
    scalar differs between library versions.  Never raises.
    """
    key = (name, size)
    try:
        return _cache[key]
    except KeyError:
        pass
    except TypeError:
        return None
    found = None
    if isinstance(name, str):
        classifier = BUILTIN.get(base_name(name).strip())
        if classifier is not None:
            try:
                found = classifier(_template_arguments(name), size)
            except Exception:  # a name we cannot parse is not a matrix
                found = None
        if len(name) <= USER_NAME_LIMIT:
            user = _user_match(name, found is not None)
            if user is not None:
                found = user.matrix_type
    _cache[key] = found
    return found


def _user_match(name, in_catalog):
    """The newest registration for ``name`` (for a catalog type: one with --override-catalog)."""
    named = _by_name.get(name)
    by_name = named[-1] if named and (named[-1].overrides or not in_catalog) else None
    for user in reversed(_by_regex.values()):
        if by_name is not None and user.serial < by_name.serial:
            break
        if (user.overrides or not in_catalog) and user.regex.fullmatch(name):
            return user
    return by_name


def register_user_type(pattern, layout=COLUMN_MAJOR, scalar="float", offset=0, shape=(4, 4),
                       overrides=False):
    """Register a user type: every type name ``pattern`` (a regex on the whole name) matches.

    The pattern is anchored (``^(?:...)$`` is added unless it is ``^...$``
    already) and checked by check_pattern.  It never changes how a catalog
    type reads unless ``overrides``.  Registering the same pattern again
    replaces it.  Returns the MatrixType; raises ValueError with the reason.
    """
    pattern, items = _anchored(pattern)
    _check_cost(items, pattern)
    regex = _compile(pattern)
    if scalar not in SCALAR_SIZES:
        raise ValueError("unknown scalar %r (expected float or double)" % (scalar,))
    offset = int(offset)
    if offset < 0:
        raise ValueError("offset must be >= 0, got %d" % offset)
    matrix_type = MatrixType("user", scalar, tuple(shape), normalize_layout(layout), offset)
    unregister_user_type(pattern)
    user = _user_types[pattern] = UserType(pattern, regex, matrix_type, bool(overrides),
                                           next(_serials))
    name = literal_name(pattern)
    if name is None:
        _by_regex[pattern] = user
    else:
        _by_name.setdefault(name, []).append(user)
    return matrix_type


def user_types():
    """The registered user types, newest first."""
    return list(reversed(_user_types.values()))


def newest_user_type():
    """The registration made last, or None."""
    return next(reversed(_user_types.values()), None)


def unregister_user_type(pattern):
    """Drop the registration of ``pattern`` (as anchored), if there is one."""
    user = _user_types.pop(pattern, None)
    _cache.clear()
    if user is None:
        return
    if _by_regex.pop(pattern, None) is None:
        name = literal_name(pattern)
        _by_name[name].remove(user)
        if not _by_name[name]:
            del _by_name[name]


# a name: word characters, ::, <>, commas, spaces, & and escaped punctuation (\*, \.)
_LITERAL_NAME = re.compile(r"\^((?:[\w:<>, &]|\\[^\w])+)\$")


def literal_name(pattern):
    """The one type name an anchored ``pattern`` matches when it is a plain name, else None."""
    if pattern.startswith("^(?:") and pattern.endswith(")$"):
        pattern = "^" + pattern[4:-2] + "$"
    match = _LITERAL_NAME.fullmatch(pattern)
    return re.sub(r"\\(.)", r"\1", match.group(1)) if match else None


def clear_user_types():
    for registrations in (_user_types, _by_name, _by_regex, _cache):
        registrations.clear()


try:  # the regex parser: re._parser from 3.11 (importing sre_parse there warns)
    from re import _constants as _sre, _parser as _sre_parse
except ImportError:  # Python 3.8 to 3.10
    import sre_constants as _sre
    import sre_parse as _sre_parse

_REPEATS = tuple(getattr(_sre, name) for name in ("MAX_REPEAT", "MIN_REPEAT", "POSSESSIVE_REPEAT")
                 if hasattr(_sre, name))
_SUBPATTERNS = tuple(getattr(_sre, name) for name in ("ATOMIC_GROUP",) if hasattr(_sre, name))
_WIDE_REPEAT = 64  # a repeat bounded above this counts as unbounded


def _parse(pattern):
    return _without_warnings(_sre_parse.parse, pattern)


def _without_warnings(step, pattern):
    """``step(pattern)``; a regex error or warning becomes a ValueError, never console text.

    Python warns (FutureWarning "possible nested set") on [[:alpha:]] and the like.
    """
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            return step(pattern)
        except (re.error, FutureWarning, DeprecationWarning) as error:
            raise ValueError("bad regex %s: %s" % (pattern, error)) from None


def anchored(pattern):
    """``pattern`` matching whole names: itself when it is ``^...$``, else ``^(?:pattern)$``.

    The group captures nothing, so the pattern's own groups keep their numbers.
    """
    return _anchored(pattern)[0]


def _anchored(pattern):
    """(anchored pattern, the parsed items of ``pattern``)."""
    if not isinstance(pattern, str) or not pattern:
        raise ValueError("empty regex")
    if len(pattern) > PATTERN_LIMIT:
        raise ValueError("regex longer than %d characters" % PATTERN_LIMIT)
    items = _parse(pattern)
    if len(items) >= 2 and items[0] == (_sre.AT, _sre.AT_BEGINNING) and \
            items[-1][0] == _sre.AT and items[-1][1] in (_sre.AT_END, _sre.AT_END_STRING):
        return pattern, items  # a top-level alternation would parse as one BRANCH item
    return "^(?:" + pattern + ")$", items


def check_pattern(pattern):
    """Refuse a regex whose matching cost could explode: raise ValueError saying why.

    Python's regex engine backtracks: ``(\\w+)+`` takes exponential time on a
    long name that almost matches.  Refused: a repeat inside a repeat, an
    alternation inside an unbounded repeat, and any pattern that could try
    more than MATCH_WAYS_LIMIT ways through a name of USER_NAME_LIMIT
    characters (an unbounded repeat ``*``, ``+``, ``{n,}`` counts as one way
    per character; ``a?`` as two; ``(a|b|c)`` as three; a sequence multiplies).
    """
    _check_cost(_parse(pattern), pattern)


MATCH_WAYS_LIMIT = 10 ** 8  # two unbounded repeats over 4096 characters, and some alternatives


def _check_cost(items, pattern):
    ways = _ways(items, pattern, None)
    if ways > MATCH_WAYS_LIMIT:
        raise ValueError("regex %s could try about %.0e ways to match a long name (more than "
                         "%.0e: too many repeats or alternatives); simplify it"
                         % (pattern, ways, MATCH_WAYS_LIMIT))


def _ways(items, pattern, enclosing):
    """How many ways the sequence ``items`` may match, at most; ``enclosing``: the repeat it is in.

    An over-estimate, capped so that it stays a small number.
    """
    ways = 1
    for op, argument in items:
        if op in _REPEATS:
            low, high, body = argument
            wide = high == _sre.MAXREPEAT or high > _WIDE_REPEAT
            if low != high and enclosing is not None:  # (a?a?)+ is as bad as (a+)+
                raise ValueError("regex %s has a repeat inside a repeat (as in (\\w+)+), which can "
                                 "take exponential time; write it without nesting" % pattern)
            inner = _ways(body, pattern, (op, wide) if high > 1 else enclosing)
            if wide:
                ways *= USER_NAME_LIMIT * inner
            else:
                ways *= (high - low + 1) * inner ** min(high, 64)
        elif op == _sre.BRANCH:
            if enclosing is not None and enclosing[1]:
                raise ValueError("regex %s has an alternation inside an unbounded repeat (as in "
                                 "(a|ab)*), which can take exponential time" % pattern)
            ways *= sum(_ways(branch, pattern, enclosing) for branch in argument[1])
        elif op == _sre.SUBPATTERN:
            ways *= _ways(argument[-1], pattern, enclosing)
        elif op in _SUBPATTERNS:
            ways *= _ways(argument, pattern, enclosing)
        elif op in (_sre.ASSERT, _sre.ASSERT_NOT):
            ways *= _ways(argument[1], pattern, enclosing)
        elif op == _sre.GROUPREF_EXISTS:
            ways *= sum(_ways(branch, pattern, enclosing) for branch in argument[1:]
                        if branch is not None)
        ways = min(ways, MATCH_WAYS_LIMIT * 1000)
    return ways


def compile_pattern(pattern):
    """The compiled regex of an anchored, checked ``pattern``; ValueError when refused."""
    check_pattern(pattern)
    return _compile(pattern)


def _compile(pattern):
    return _without_warnings(re.compile, pattern)


def array_type(scalar, element_count):
    """The MatrixType for a plain C array of ``element_count`` float or double, or None."""
    if scalar not in SCALAR_SIZES or element_count != 16:
        return None
    return MatrixType("arrays", scalar, (4, 4), None, 0)


ARRAY_MODES = ("auto", "on", "off", COLUMN_MAJOR, ROW_MAJOR)


def array_layout(values, mode="auto", tolerance=1e-5):
    """The layout in which the 16 ``values`` of a plain array read as a transform, or None.

    ``auto``: only when the numbers are one -- bottom row (0, 0, 0, 1), or a
    perspective bottom row (0, 0, +-1, 0), in either layout (column-major
    wins a tie); ``on``: always, column-major unless only row-major fits;
    ``off``: never; a layout name: always that layout.
    """
    if mode == "off":
        return None
    if mode in (COLUMN_MAJOR, ROW_MAJOR):
        return mode
    for layout, bottom in ((COLUMN_MAJOR, (values[3], values[7], values[11], values[15])),
                           (ROW_MAJOR, tuple(values[12:16]))):
        if _is_transform_bottom_row(bottom, tolerance):
            return layout
    return COLUMN_MAJOR if mode == "on" else None


def _is_transform_bottom_row(bottom, tolerance):
    x, y, z, w = bottom
    if abs(x) > tolerance or abs(y) > tolerance:
        return False
    affine = abs(z) <= tolerance and abs(w - 1.0) <= tolerance
    perspective = abs(abs(z) - 1.0) <= tolerance and abs(w) <= tolerance
    return affine or perspective
