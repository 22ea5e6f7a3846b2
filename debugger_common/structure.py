"""Transforms recognised by their structure: no catalog entry, no registration.

A struct, class or union is read as a transform when its type name says it is one and its
storage is exactly the scalars of one:

- the name's words (CamelCase, ``_`` and digits split it; template arguments and namespaces
  are left out): ``mat``, ``matrix``, ``mtx``, ``transform``, ``xform``, ``affine``, or a
  size such as ``4x4``, ``3x4``, ``3x3`` -- a matrix; ``quat``, ``quaternion``, ``quatf``,
  ``quatd``, ``versor``, ``rotation``, ``orientation`` -- a quaternion;
- its storage, members flattened in memory order (nested structs, arrays, SIMD and
  ``ext_vector_type`` vectors; of a union, its first member only): all of one floating
  type, ``float`` or ``double``, and 16, 12 or 9 of them (a 4x4, a 3x4 of rows, a 3x3) or 6
  (a 2D affine: xx, yx, xy, yy, x0, y0 in memory order, as cairo and CGAffineTransform store
  it) for a matrix; 4 for a quaternion.  An integer, a pointer or another count anywhere
  makes it no candidate.

Member names decide the grid where they encode one: ``m00`` ... ``m33`` or ``m11`` ...
``m44`` (also ``_11`` ... ``_44``), ``a1`` ... ``d4``, ``m0`` ... ``m15``.  The names say
where an element sits in the grid, not whether the first index is the row or the column;
the numbers decide that, as for a plain array -- a transform's bottom row (0, 0, 0, 1)
sits on one side only -- and when both fit and read differently the summary says which it
assumed.  Without such names, memory order is the grid's.  A quaternion's members name its
components (``x``, ``y``, ``z``, ``w``; ``i``, ``j``, ``k``, ``r``; a scalar ``w``, ``r`` or
``s`` beside three others); four unnamed ones (an array or a 4-vector) are x, y, z, w, as
Apple's ``simd_quatf`` and most libraries store them.

A candidate whose numbers form no transform keeps the debugger's own display, as plain
arrays do.  The family ``structure`` turns the whole rule off.  Decided once per type (the
adapters cache the answer by type name), never per value.
"""

from __future__ import annotations

import re
from typing import List, Optional, Tuple

from matrix_decompose.layout import COLUMN_MAJOR

from . import catalog
from .catalog import MATRIX, PLANAR, QUATERNION, MatrixType

STRUCTURE_FAMILY = catalog.STRUCTURE_FAMILY
MATRIX_WORDS = frozenset(("mat", "matrix", "mtx", "transform", "xform", "affine"))
QUATERNION_WORDS = frozenset(("quat", "quaternion", "quatf", "quatd", "versor", "rotation",
                              "orientation"))
_SIZE_IN_NAME = re.compile(r"[34]x[34]")
_WORD = re.compile(r"[A-Z]+(?![a-z])|[A-Z]?[a-z]+|\d+")
_MATRIX_COUNTS = {16: (4, 4), 12: (3, 4), 9: (3, 3)}
_MOST_LEAVES = 16
_DEEPEST = 8
# member names that place an element in the grid: (regex, the two indices' base)
_GRID_NAMES = (
    (re.compile(r"^_?m?([0-4])([0-4])$"), None),  # m00..m33, m11..m44, _11.._44: base told
    (re.compile(r"^([a-d])([1-4])$"), 1),  # Assimp: a1..d4, a row per letter
)
_FLAT_INDEX = re.compile(r"^m([0-9]|1[0-5])$")  # raylib: m0..m15
_SCALAR_PART = ("w", "r", "s", "real", "scalar")


class _NoCandidate(Exception):
    pass


def words(name: str) -> List[str]:
    """The lowercase words of a type name's last component, without template arguments.

    >>> words("ns::CATransform3D"), words("simd_float4x4<float>")
    (['ca', 'transform', '3', 'd'], ['simd', 'float', '4', 'x', '4'])
    """
    last = catalog.base_name(name).split("::")[-1]
    return [word.lower() for word in _WORD.findall(last)]


def named_like(name: str) -> Optional[str]:
    """"matrix", "quaternion" or None: what the type's name says it holds."""
    found = set(words(name))
    if found & QUATERNION_WORDS:
        return QUATERNION
    last = catalog.base_name(name).split("::")[-1].lower()
    if found & MATRIX_WORDS or _SIZE_IN_NAME.search(last) or "xform" in last:
        return MATRIX
    return None


def classify(types, struct_type, name: str) -> Optional[MatrixType]:
    """The MatrixType a struct type's name and storage tell (see the module), or None.

    ``types`` is an adapter's walker interface (debugger_common.walker) with ``scalar(t)``:
    "float", "double", another scalar's name, or None for no scalar.
    """
    wanted = named_like(name)
    if wanted is None:
        return None
    try:
        leaves = _leaves(types, struct_type)
    except _NoCandidate:
        return None
    scalars = {scalar for _, _, scalar in leaves}
    if len(scalars) != 1 or not scalars <= {"float", "double"}:
        return None
    scalar = scalars.pop()
    count = len(leaves)
    if wanted == QUATERNION:
        return _quaternion(leaves, scalar) if count == 4 else None
    if count == 6:
        return _planar(leaves, scalar)
    shape = _MATRIX_COUNTS.get(count)
    if shape is None:
        return None
    offsets = _grid_order(leaves, shape)
    return MatrixType(STRUCTURE_FAMILY, scalar, shape, None, min(offsets), MATRIX, offsets)


def _leaves(types, root) -> List[Tuple[str, int, str]]:
    """(member name, byte offset, scalar) of every scalar of ``root``, in memory order."""
    found: List[Tuple[str, int, str]] = []

    def walk(current, offset, name, depth):
        if len(found) > _MOST_LEAVES or depth > _DEEPEST:
            raise _NoCandidate()
        scalar = types.scalar(current)
        if scalar is not None:
            found.append((name, offset, scalar))
            return
        kind = types.kind(current)
        if kind == "array":
            element = types.target(current)
            size = types.size(element)
            if not size:
                raise _NoCandidate()
            for index in range(types.size(current) // size):
                walk(element, offset + index * size, "%s[%d]" % (name, index), depth + 1)
        elif kind == "struct":
            end = offset
            for member, member_offset, member_type, _ in types.fields(current):
                start = offset + member_offset
                if start < end:  # a union's other members, over the first one
                    continue
                walk(member_type, start, member or name, depth + 1)
                end = max(end, start + types.size(member_type))
        else:
            raise _NoCandidate()

    walk(root, 0, "", 0)
    return found


def _grid_order(leaves, shape) -> tuple:
    """The leaves' byte offsets in grid order (the first index major): the order their names
    give where they encode a grid, else memory order."""
    names = [_last_name(name) for name, _, _ in leaves]
    offsets = [offset for _, offset, _ in leaves]
    positions = _named_positions(names, shape[1])
    if positions is None:
        return tuple(offsets)
    return tuple(offset for _, offset in sorted(zip(positions, offsets)))


def _named_positions(names, columns) -> Optional[List[int]]:
    """The grid index (first * columns + second) each name gives, or None when the names
    encode no grid (all must, each place once)."""
    flat = [_FLAT_INDEX.match(name) for name in names]
    if all(flat):
        positions = [int(match.group(1)) for match in flat]  # type: ignore[union-attr]
        return positions if sorted(positions) == list(range(len(names))) else None
    for pattern, base in _GRID_NAMES:
        matches = [pattern.match(name) for name in names]
        if not all(matches):
            continue
        pairs = [(match.group(1), match.group(2)) for match in matches]  # type: ignore
        if base == 1:
            indices = [("abcd".index(first), int(second) - 1) for first, second in pairs]
        else:
            digits = [int(value) for pair in pairs for value in pair]
            shift = 1 if min(digits) == 1 else 0
            indices = [(int(first) - shift, int(second) - shift) for first, second in pairs]
        if any(not (0 <= first < 4 and 0 <= second < 4) for first, second in indices):
            return None
        positions = [first * columns + second for first, second in indices]
        if len(set(positions)) != len(positions):
            return None
        ranked = sorted(positions)
        return [ranked.index(position) for position in positions]
    return None


def _last_name(path: str) -> str:
    return path.rsplit(".", 1)[-1].lower()


def _planar(leaves, scalar) -> Optional[MatrixType]:
    """Six scalars of a 2D affine, in PLANAR's order (xx, yx, xy, yy, x0, y0): unnamed (an
    array) or named as a library names them in that order; other names are no candidate
    (``x, y, angle, sx, sy, ...`` are parameters, not a matrix)."""
    names = tuple(_last_name(name) for name, _, _ in leaves)
    if names not in _PLANAR_NAMES and not all("[" in name for name, _, _ in leaves):
        return None
    return MatrixType(STRUCTURE_FAMILY, scalar, None, COLUMN_MAJOR, 0, PLANAR,
                      tuple(offset for _, offset, _ in leaves))


# member names of 2D affines stored in PLANAR's order: CGAffineTransform (x' = a x + c y +
# tx), cairo, euclid's Transform2D and other row-vector 3x2s (x' = m11 x + m21 y + m31)
_PLANAR_NAMES = {("a", "b", "c", "d", "tx", "ty"), ("xx", "yx", "xy", "yy", "x0", "y0"),
                 ("m11", "m12", "m21", "m22", "m31", "m32"),
                 ("_11", "_12", "_21", "_22", "_31", "_32")}


def _quaternion(leaves, scalar) -> Optional[MatrixType]:
    """A quaternion whose components the member names give (see the module); None when the
    names are others (an axis and an angle, Euler angles)."""
    names = [_component_name(name) for name, _, _ in leaves]
    offsets = [offset for _, offset, _ in leaves]
    by_name = dict(zip(names, offsets))
    scalar_parts = [index for index, name in enumerate(names) if name in _SCALAR_PART]
    if set(by_name) == {"x", "y", "z", "w"}:
        elements = tuple(by_name[axis] for axis in "wxyz")
    elif set(by_name) == {"i", "j", "k", "r"}:
        elements = tuple(by_name[axis] for axis in "rijk")
    elif len(scalar_parts) == 1 and _vector_part(leaves, names, scalar_parts[0]):
        w = scalar_parts[0]  # a scalar beside a 3-vector (GLKQuaternion's v and s)
        elements = (offsets[w],) + tuple(offset for index, offset in enumerate(offsets)
                                         if index != w)
    elif all("[" in name for name, _, _ in leaves):  # an array or a 4-vector: x, y, z, w
        elements = (offsets[3], offsets[0], offsets[1], offsets[2])
    else:
        return None
    return MatrixType(STRUCTURE_FAMILY, scalar, None, COLUMN_MAJOR, 0, QUATERNION,
                      elements)


def _vector_part(leaves, names, scalar_index) -> bool:
    """Whether the three leaves beside the scalar part are a vector: x, y, z or an array."""
    others = [index for index in range(4) if index != scalar_index]
    return [names[index] for index in others] == ["x", "y", "z"] or \
        all("[" in leaves[index][0] for index in others)


def _component_name(path: str) -> str:
    """"x" for members named x, X, qx, m_x, _x; the name itself otherwise."""
    name = _last_name(path).split("[", 1)[0]
    short = name.lstrip("_").replace("m_", "", 1)
    if len(short) == 2 and short[0] == "q":
        short = short[1]
    return short
