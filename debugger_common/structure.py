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

Composites -- a transform stored as its parts, whatever the type is called -- are read by
their members' names (lowercase, without ``m_``, ``_`` or an ``m`` before a capital): a
rotation named ``basis``, ``rotation``, ``rot``, ``orientation``, ``attitude``,
``quaternion``, ``quat``, ``M``, ``R`` or ``q`` beside a translation named ``origin``,
``translation``, ``position``, ``pos``, ``location``, ``p`` or ``t``, and beside a quaternion
optionally a scale (``scale``, ``scaling``, ``s``), with no other member.  The rotation is a
quaternion (four scalars named as above, or a catalog quaternion: glm's, Eigen's), or a 3x3
whose layout is told -- a catalog 3x3 (glm::mat3, Eigen::Matrix3f) or three 3-vectors named
``rows`` (of M, acting on column vectors, as Godot's Basis keeps them) or ``columns``/``cols``;
a 3x3 of nine unnamed scalars is no candidate, since both of a rotation's readings are
rotations, each the other's inverse.  Parts nest: a pose of a point struct and a quaternion
struct reads as one transform (basis + origin: a 3x4; quaternion + translation [+ scale]:
TRS, scale 1 without one).  2D alike: a rotation stored as its sine and cosine (``s``/``sin``,
``c``/``cos``, flat or as a member of its own), or a 2x2 basis of two 2-vectors named ``rows``
or ``columns``/``cols``, beside a 2-vector translation.  A composite's
numbers must form a transform (``forms_transform``): finite, a unit rotation, orthogonal
basis columns.

A candidate whose numbers form no transform keeps the debugger's own display, as plain
arrays do.  The ``matrix`` report names the rule that matched (``MatrixType.rule``).
The family ``structure`` turns the whole rule off.  Decided once per type (the
adapters cache the answer by type name), never per value.
"""

from __future__ import annotations

import math
import re

from matrix_decompose.layout import COLUMN_MAJOR, ROW_MAJOR

from . import catalog
from .catalog import MATRIX, PLANAR, QUATERNION, TRS, MatrixType

TYPE_CHECKING = False  # typing for the type checker only: the debuggers never import it for us
if TYPE_CHECKING:
    from typing import Any, List, Optional, Sequence, Tuple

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


def classify(types: Any, struct_type: Any, name: str) -> Optional[MatrixType]:
    """The MatrixType a struct type's name and storage tell (see the module), or None.

    ``types`` is an adapter's walker interface (debugger_common.walker) with ``scalar(t)``:
    "float", "double", another scalar's name, or None for no scalar.  Members named as a
    transform's parts (a composite) decide before the name does.
    """
    composite = _composite(types, struct_type)
    if composite is not None:
        return composite
    wanted = named_like(name)
    if wanted is None:
        return None
    found = _scalar_leaves(types, struct_type)
    if found is None:
        return None
    leaves, scalar = found
    count = len(leaves)
    said = "type name %s, %d %ss" % (_said_by(name), count, scalar)
    if wanted == QUATERNION:
        return _quaternion(leaves, scalar, said) if count == 4 else None
    if count == 6:
        return _planar(leaves, scalar, said)
    shape = _MATRIX_COUNTS.get(count)
    if shape is None:
        return None
    offsets, told = _grid_order(leaves, shape)
    rule = said + (", grid from member names" if told else ", memory order") + \
        ", layout from the numbers"
    return MatrixType(STRUCTURE_FAMILY, scalar, shape, None, min(offsets), MATRIX, offsets,
                      rule=rule)


def _said_by(name: str) -> str:
    """How a type's name said what it holds: "'transform'" (its words), "'4x4'"."""
    found = [word for word in words(name) if word in MATRIX_WORDS | QUATERNION_WORDS]
    if found:
        return "'%s'" % found[0]
    size = _SIZE_IN_NAME.search(catalog.base_name(name).lower())
    return "'%s'" % (size.group(0) if size else "xform")


def _scalar_leaves(types, root) -> Optional[Tuple[List[Tuple[str, int, str]], str]]:
    """(leaves, "float" or "double") of a type whose every scalar is of that one floating
    type; None for any other storage."""
    try:
        leaves = _leaves(types, root)
    except _NoCandidate:
        return None
    scalars = {scalar for _, _, scalar in leaves}
    if len(scalars) != 1 or not scalars <= {"float", "double"}:
        return None
    return leaves, scalars.pop()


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
                walk(member_type, start, _joined(name, member), depth + 1)
                end = max(end, start + types.size(member_type))
        else:
            raise _NoCandidate()

    walk(root, 0, "", 0)
    return found


def _joined(path: str, member: Optional[str]) -> str:
    """"rows[0].x": a member's path below ``path`` (an anonymous member adds nothing)."""
    if not member:
        return path
    return path + "." + member if path else member


def _unnamed(path: str) -> bool:
    """Whether a leaf is an array's element, not a named member (``q[2]``, ``v.e[0]``)."""
    return "[" in _last_name(path)


def _grid_order(leaves, shape) -> Tuple[tuple, bool]:
    """The leaves' byte offsets in grid order (the first index major) -- the order their
    names give where they encode a grid, else memory order -- and whether the names gave it."""
    names = [_last_name(name) for name, _, _ in leaves]
    offsets = [offset for _, offset, _ in leaves]
    positions = _named_positions(names, shape[1])
    if positions is None:
        return tuple(offsets), False
    return tuple(offset for _, offset in sorted(zip(positions, offsets))), True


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


def _planar(leaves, scalar, said) -> Optional[MatrixType]:
    """Six scalars of a 2D affine, in PLANAR's order (xx, yx, xy, yy, x0, y0): unnamed (an
    array) or named as a library names them in that order; other names are no candidate
    (``x, y, angle, sx, sy, ...`` are parameters, not a matrix)."""
    names = tuple(_last_name(name) for name, _, _ in leaves)
    if names not in _PLANAR_NAMES and not all(_unnamed(name) for name, _, _ in leaves):
        return None
    how = "members " + ", ".join(names) if names in _PLANAR_NAMES else "an array"
    return MatrixType(STRUCTURE_FAMILY, scalar, None, COLUMN_MAJOR, 0, PLANAR,
                      tuple(offset for _, offset, _ in leaves),
                      rule="%s, a 2D affine (%s)" % (said, how))


# member names of 2D affines stored in PLANAR's order: CGAffineTransform (x' = a x + c y +
# tx), cairo, euclid's Transform2D and other row-vector 3x2s (x' = m11 x + m21 y + m31)
_PLANAR_NAMES = {("a", "b", "c", "d", "tx", "ty"), ("xx", "yx", "xy", "yy", "x0", "y0"),
                 ("m11", "m12", "m21", "m22", "m31", "m32"),
                 ("_11", "_12", "_21", "_22", "_31", "_32")}


def _quaternion(leaves, scalar, said) -> Optional[MatrixType]:
    """A quaternion whose components the member names give (see the module); None when the
    names are others (an axis and an angle, Euler angles)."""
    found = _quaternion_elements(leaves)
    if found is None:
        return None
    elements, how = found
    return MatrixType(STRUCTURE_FAMILY, scalar, None, COLUMN_MAJOR, 0, QUATERNION,
                      elements, rule="%s, a quaternion (%s)" % (said, how))


def _quaternion_elements(leaves) -> Optional[Tuple[tuple, str]]:
    """(offsets of w, x, y, z, how their order was told) of four leaves, or None."""
    names = [_component_name(name) for name, _, _ in leaves]
    offsets = [offset for _, offset, _ in leaves]
    by_name = dict(zip(names, offsets))
    scalar_parts = [index for index, name in enumerate(names) if name in _SCALAR_PART]
    how = "members " + ", ".join(names)
    if set(by_name) == {"x", "y", "z", "w"}:
        return tuple(by_name[axis] for axis in "wxyz"), how
    if set(by_name) == {"i", "j", "k", "r"}:
        return tuple(by_name[axis] for axis in "rijk"), how
    if len(scalar_parts) == 1 and _vector_part(leaves, names, scalar_parts[0]):
        w = scalar_parts[0]  # a scalar beside a 3-vector (GLKQuaternion's v and s)
        return (offsets[w],) + tuple(offset for index, offset in enumerate(offsets)
                                     if index != w), how
    if all(_unnamed(name) for name, _, _ in leaves):  # an array or a 4-vector: x, y, z, w
        return (offsets[3], offsets[0], offsets[1], offsets[2]), "unnamed: x, y, z, w"
    return None


def _vector_part(leaves, names, scalar_index) -> bool:
    """Whether the three leaves beside the scalar part are a vector: x, y, z or an array."""
    others = [index for index in range(4) if index != scalar_index]
    return [names[index] for index in others] == ["x", "y", "z"] or \
        all(_unnamed(leaves[index][0]) for index in others)


def _component_name(path: str) -> str:
    """"x" for members named x, X, qx, m_x, _x; the name itself otherwise."""
    name = _last_name(path).split("[", 1)[0]
    short = name.lstrip("_").replace("m_", "", 1)
    if len(short) == 2 and short[0] == "q":
        short = short[1]
    return short


# -- composites: a transform's parts as members ---------------------------------------------

# a part's member name (lowercase, without m_, _ or an m before a capital) -> its role
ROTATION_PARTS = frozenset(("basis", "rotation", "rot", "orientation", "orient", "attitude",
                            "quaternion", "quat", "m", "r", "q"))
TRANSLATION_PARTS = frozenset(("origin", "translation", "trans", "position", "pos",
                               "location", "p", "t"))
SCALE_PARTS = frozenset(("scale", "scaling", "s"))
SINE_PARTS, COSINE_PARTS = frozenset(("s", "sin", "sine")), frozenset(("c", "cos", "cosine"))
_VECTORS = re.compile(r"^(rows|columns|cols)\[([0-2])\]")  # a basis as 2 or 3 vectors
_COMPOSITE = "composite, members "  # how a composite's rule begins (forms_transform reads it)
# how far a candidate's rotation may be from unit length and still read as one: a library's
# own rounding stays far below, uninitialised memory rarely comes this close
UNIT_SLACK = 0.01


def _composite(types, struct_type) -> Optional[MatrixType]:
    """A transform stored as parts, each a member named for its role (see the module):
    a rotation (3x3 basis, quaternion; 2D: sine and cosine) and a translation, a scale
    beside a quaternion; any other member makes it no candidate.  None otherwise."""
    fields = types.fields(struct_type)
    if not 2 <= len(fields) <= 3 or any(is_base for _, _, _, is_base in fields):
        return None
    parts: dict = {}
    scalars = set()
    for member, offset, member_type, _ in fields:
        part = _part(types, _part_name(member), member_type)
        if part is None or part[0] in parts:
            return None
        role, scalar, offsets, how = part
        parts[role] = (member, tuple(offset + element for element in offsets), how)
        scalars.add(scalar)
    if len(scalars) != 1:
        return None
    return _assembled(parts, scalars.pop())


def _part_name(member: Optional[str]) -> str:
    """"origin" for members named origin, m_origin, mOrigin, origin_, _origin."""
    name = member or ""
    if len(name) > 2 and name[0] == "m" and name[1].isupper():
        name = name[1:]
    name = name.lower().strip("_")
    return name[2:] if name.startswith("m_") else name


def _part(types, name, member_type):
    """(role, scalar, byte offsets in the role's order, how it was told) of one member, or
    None.  Roles: "quaternion" (w, x, y, z), "basis" (3x3, row by row), "rotation2d" (sin,
    cos), "sine", "cosine", "translation" (x, y, z), "translation2d", "scale"."""
    if not (name in ROTATION_PARTS or name in TRANSLATION_PARTS or name in SCALE_PARTS or
            name in SINE_PARTS or name in COSINE_PARTS):
        return None
    found = _scalar_leaves(types, member_type)
    if found is None:
        return None
    leaves, scalar = found
    offsets = tuple(offset for _, offset, _ in leaves)
    count = len(leaves)
    if name in ROTATION_PARTS:
        rotation = _rotation_part(types, member_type, leaves)
        if rotation is not None:
            return (rotation[0], scalar) + rotation[1:]
    if name in TRANSLATION_PARTS and count in (2, 3):
        return ("translation" if count == 3 else "translation2d"), scalar, offsets, ""
    if name in SCALE_PARTS and count == 3:
        return "scale", scalar, offsets, ""
    if count == 1 and name in SINE_PARTS | COSINE_PARTS:
        return ("sine" if name in SINE_PARTS else "cosine"), scalar, offsets, ""
    return None


def _rotation_part(types, member_type, leaves):
    """(role, offsets, how) of a rotation member: a catalog quaternion or 3x3 (its entry
    says the layout), a quaternion by its components' names, three vectors named rows or
    columns, or a sine and a cosine (2D); None for any other (a 3x3 of unknown layout: both
    of its readings are rotations, each the other's inverse)."""
    known = getattr(types, "matrix_type", None)
    matrix_type = known(member_type) if known is not None else None
    if matrix_type is not None and matrix_type.family != STRUCTURE_FAMILY:
        return _catalog_rotation(matrix_type)
    count = len(leaves)
    if count == 4:
        quaternion = _quaternion_elements(leaves)
        return _basis_of_vectors(leaves, 2) if quaternion is None else \
            ("quaternion", quaternion[0], "quaternion, " + quaternion[1])
    if count == 9:
        return _basis_of_vectors(leaves, 3)
    names = [_part_name(_last_name(path)) for path, _, _ in leaves]
    if count == 2 and names[0] in SINE_PARTS | COSINE_PARTS and \
            {names[0] in SINE_PARTS, names[1] in SINE_PARTS} == {True, False}:
        sine, cosine = (0, 1) if names[0] in SINE_PARTS else (1, 0)
        return "rotation2d", (leaves[sine][1], leaves[cosine][1]), "sine, cosine"
    return None


def _catalog_rotation(matrix_type):
    """(role, offsets, how) of a member the catalog reads: a quaternion, or a 3x3 of a known
    layout; None for the others (a 4x4, a mapped matrix)."""
    if matrix_type.pointer is not None or matrix_type.members is not None:
        return None
    how = "%s %s" % (matrix_type.family, matrix_type.kind)
    if matrix_type.kind == QUATERNION:
        return "quaternion", matrix_type.elements, how
    if matrix_type.kind != MATRIX or matrix_type.shape != (3, 3) or matrix_type.layout is None:
        return None
    size = catalog.SCALAR_SIZES[matrix_type.scalar]
    stored = matrix_type.elements or tuple(matrix_type.offset + index * size
                                           for index in range(9))
    if matrix_type.layout == COLUMN_MAJOR:
        stored = tuple(stored[column * 3 + row] for row in range(3) for column in range(3))
    return "basis", stored, "%s 3x3, %s" % (matrix_type.family, matrix_type.layout)


def _basis_of_vectors(leaves, size):
    """A ``size`` x ``size`` basis stored as vectors named rows or columns (of M, acting on
    column vectors: Godot's Basis keeps rows), else None: ("basis", offsets row by row, how)
    of a 3x3, ("basis2d", offsets in PLANAR's order m00, m10, m01, m11, how) of a 2x2."""
    matches = [_VECTORS.match(path.lower()) for path, _, _ in leaves]
    if not all(matches):
        return None
    words_found = {match.group(1) for match in matches}  # type: ignore[union-attr]
    vectors = [int(match.group(2)) for match in matches]  # type: ignore[union-attr]
    if len(words_found) != 1 or vectors != [index // size for index in range(size * size)]:
        return None
    offsets = [offset for _, offset, _ in leaves]
    word = words_found.pop()
    how = "%dx%d as %s" % (size, size, word)
    if size == 2:  # PLANAR's order is column by column
        return "basis2d", tuple(offsets if word != "rows" else
                                (offsets[0], offsets[2], offsets[1], offsets[3])), how
    if word != "rows":
        offsets = [offsets[column * 3 + row] for row in range(3) for column in range(3)]
    return "basis", tuple(offsets), how


def _assembled(parts, scalar) -> Optional[MatrixType]:
    """The MatrixType of a composite's parts (role -> (member, offsets, how)), or None."""
    roles = set(parts)
    if roles in ({"basis", "translation"}, {"quaternion", "translation"},
                 {"quaternion", "translation", "scale"}):
        rotation = parts.get("basis") or parts["quaternion"]
        rule = _COMPOSITE + "%s (%s) + %s (translation)" % (
            rotation[0], rotation[2], parts["translation"][0])
        if "scale" in parts:
            rule += " + %s (scale)" % parts["scale"][0]
        if "basis" in parts:  # a 3x4 row by row: the basis's row, then the origin's element
            basis, origin = parts["basis"][1], parts["translation"][1]
            elements = tuple(basis[3 * row + column] if column < 3 else origin[row]
                             for row in range(3) for column in range(4))
            return MatrixType(STRUCTURE_FAMILY, scalar, (3, 4), ROW_MAJOR, min(elements),
                              MATRIX, elements, rule=rule)
        elements = parts["translation"][1] + rotation[1] + parts.get("scale", (0, ()))[1]
        return MatrixType(STRUCTURE_FAMILY, scalar, None, COLUMN_MAJOR, min(elements), TRS,
                          elements, rule=rule)
    if roles == {"basis2d", "translation2d"}:  # PLANAR's six: the basis's, then the origin's
        basis, origin = parts["basis2d"], parts["translation2d"]
        return MatrixType(STRUCTURE_FAMILY, scalar, None, COLUMN_MAJOR,
                          min(basis[1] + origin[1]), PLANAR, basis[1] + origin[1],
                          rule=_COMPOSITE + "%s (%s) + %s (translation)" % (
                              basis[0], basis[2], origin[0]))
    if roles in ({"sine", "cosine", "translation2d"}, {"rotation2d", "translation2d"}):
        if "rotation2d" in parts:
            angle, how = parts["rotation2d"][1], parts["rotation2d"][0]
        else:
            angle = parts["sine"][1] + parts["cosine"][1]
            how = "%s, %s" % (parts["sine"][0], parts["cosine"][0])
        elements = parts["translation2d"][1] + angle
        rule = _COMPOSITE + "%s (sine, cosine) + %s (translation)" % (
            how, parts["translation2d"][0])
        return MatrixType(STRUCTURE_FAMILY, scalar, None, COLUMN_MAJOR, min(elements), PLANAR,
                          elements, rule=rule)
    return None


def forms_transform(matrix_type: MatrixType, values: Sequence[float]) -> bool:
    """Whether the ``values`` of a type recognised by its structure with a fixed layout form
    a transform (else the debugger's own display is kept).  A composite's must: finite, its
    rotation within UNIT_SLACK of unit length (a quaternion's norm; 2D: sin^2 + cos^2), its
    scale not zero, its basis's columns orthogonal (a rotation and a scale).  A quaternion or
    2D affine its type's name announces always reads: its reading says what is wrong (a
    zero or non-unit quaternion, a degenerate affine)."""
    kind = matrix_type.kind
    composite = (matrix_type.rule or "").startswith(_COMPOSITE)
    if kind == QUATERNION or (kind == PLANAR and len(values) != 4 and not composite):
        return True
    if not all(value - value == 0.0 for value in values):
        return False
    if kind == TRS:
        return _unit(values[3:7]) and all(values[7:10])
    if kind == PLANAR and len(values) == 4:
        return abs(values[2] * values[2] + values[3] * values[3] - 1.0) <= 2 * UNIT_SLACK
    if kind == PLANAR:  # a 2x2 basis beside an origin: orthogonal columns, neither zero
        xx, yx, xy, yy = values[:4]
        x_length, y_length = math.hypot(xx, yx), math.hypot(xy, yy)
        return x_length > 0.0 and y_length > 0.0 and \
            abs(xx * xy + yx * yy) <= UNIT_SLACK * x_length * y_length
    return catalog.array_layout(values, "auto") == matrix_type.layout


def _unit(quaternion) -> bool:
    return abs(math.sqrt(sum(value * value for value in quaternion)) - 1.0) <= UNIT_SLACK
