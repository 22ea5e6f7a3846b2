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

import re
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


class UserType(namedtuple("UserType", "pattern regex matrix_type")):
    __slots__ = ()


_user_types = []
_cache = {}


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
        for user in _user_types:
            if user.regex.search(name):
                found = user.matrix_type
                break
        else:
            classifier = BUILTIN.get(base_name(name).strip())
            if classifier is not None:
                try:
                    found = classifier(_template_arguments(name), size)
                except Exception:  # a name we cannot parse is not a matrix
                    found = None
    _cache[key] = found
    return found


def register_user_type(pattern, layout=COLUMN_MAJOR, scalar="float", offset=0, shape=(4, 4)):
    """Register a user type: every type name ``pattern`` (a regex, search semantics) matches.

    Registering the same pattern again replaces it.  Returns the MatrixType.
    """
    regex = re.compile(pattern)
    if scalar not in SCALAR_SIZES:
        raise ValueError("unknown scalar %r (expected float or double)" % (scalar,))
    offset = int(offset)
    if offset < 0:
        raise ValueError("offset must be >= 0, got %d" % offset)
    matrix_type = MatrixType("user", scalar, tuple(shape), normalize_layout(layout), offset)
    _user_types[:] = [user for user in _user_types if user.pattern != pattern]
    _user_types.insert(0, UserType(pattern, regex, matrix_type))
    _cache.clear()
    return matrix_type


def user_types():
    """The registered user types, newest first."""
    return list(_user_types)


def clear_user_types():
    del _user_types[:]
    _cache.clear()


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
