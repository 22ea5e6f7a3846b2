"""User registrations: the types a `matrix register` line or a `.matrix-types` file adds.

One object, ``REGISTRATIONS``, holds them all and says when they change:
every cache of answers derived from the catalog is a ``CatalogCache`` it
made, which it empties on each change (a registration may make any name a
matrix), so a cached answer is never stale and a lookup never checks a
generation number on its hot path.
"""

from __future__ import annotations

import itertools
import re
import weakref
from collections import namedtuple

from matrix_decompose.kinds import SHAPE_COUNTS
from matrix_decompose.layout import COLUMN_MAJOR, ROW_MAJOR, normalize_layout

from .model import (MATRIX, PLANAR, QUATERNION, SCALAR_SIZES, TRS, USER, MatrixType,
                    planar_elements, quaternion_elements, strided)
from .patterns import USER_NAME_LIMIT, safe_regex

TYPE_CHECKING = False  # typing for the type checker only (see model)
if TYPE_CHECKING:
    from typing import Dict, List, Optional, Sequence

USER_FAMILY = USER


class UserType(namedtuple("UserType", "pattern regex matrix_type overrides serial")):
    """A registration: ``pattern`` anchored; ``overrides`` lets it shadow a catalog type;
    ``serial`` orders registrations (the newest match wins)."""

    __slots__ = ()


class CatalogCache(dict):
    """A dict of answers derived from the catalog, emptied whenever the registrations
    change; make one with ``REGISTRATIONS.cache()``."""

    __slots__ = ("__weakref__",)


class Registrations:
    """Every user registration, found by plain name or by regex, and who to tell of a change.

    A pattern that is one plain name ("^MyMatrix$") is found by name with a
    dictionary hit; only the others are matched one by one.
    """

    def __init__(self) -> None:
        self._all: Dict[str, UserType] = {}  # anchored pattern -> UserType, oldest first
        # type name -> [UserType] of the plain-name patterns, oldest first
        self._by_name: Dict[str, List[UserType]] = {}
        # anchored pattern -> UserType, the other patterns, oldest first
        self._by_regex: Dict[str, UserType] = {}
        self._serials = itertools.count()
        # weak references: a cache dropped by its owner is forgotten
        self._caches: List[weakref.ref[CatalogCache]] = []
        # bumped on every change: what a cache filled at another generation said may be stale
        self.generation = 0

    def cache(self) -> CatalogCache:
        """A new cache that this object empties whenever the registrations change."""
        cache = CatalogCache()
        self._caches.append(weakref.ref(cache))
        return cache

    def _changed(self):
        self.generation += 1
        alive = []
        for reference in self._caches:
            cache = reference()
            if cache is not None:
                cache.clear()
                alive.append(reference)
        self._caches = alive

    def register(self, pattern: str, layout: str = COLUMN_MAJOR, scalar: str = "float",
                 offset: int = 0, shape: Sequence[int] = (4, 4), kind: str = MATRIX,
                 stride: Optional[int] = None, components: str = "xyzw",
                 members: Optional[Dict[str, str]] = None,
                 overrides: bool = False) -> MatrixType:
        """Register a user type: every type name ``pattern`` (a regex on the whole
        name) matches.

        ``kind`` is matrix (``shape`` 4x4, 3x4 or 3x3 in ``layout``, ``stride``
        bytes from one column -- column-major -- or row -- row-major -- to the
        next), basis-origin (``members`` {"basis", "origin"}: a 3x3 of rows
        ``stride`` bytes apart and a 3-vector), quaternion (four scalars in
        ``components`` order, or ``members`` {"w", "x", "y", "z"}), trs
        (``members`` {"translation", "rotation", "scale"}, the rotation in
        ``components`` order) or 2d (six scalars m00, m10, m01, m11, m02, m12;
        with ``shape`` 3x3, the whole 3x3 in ``layout``).  The pattern is
        anchored (``^(?:...)$`` is added unless it is ``^...$`` already) and
        checked by check_pattern; it never changes how a catalog type reads
        unless ``overrides``.  Registering the same pattern again replaces it.
        Returns the MatrixType; raises ValueError with the reason.

        >>> registrations = Registrations()
        >>> registrations.register("^MyMatrix$", layout="row-major", scalar="double")
        MatrixType(family='user', scalar='double', shape=(4, 4), layout='row-major', offset=0, \
kind='matrix', elements=None, members=None, pointer=None, rule=None, \
declared=None)
        >>> registrations.match("MyMatrix", in_catalog=False).pattern
        '^MyMatrix$'
        """
        pattern, regex = safe_regex(pattern)
        matrix_type = user_matrix_type(layout, scalar, offset, shape, kind, stride, components,
                                       members or {})
        self.unregister(pattern)
        user = self._all[pattern] = UserType(pattern, regex, matrix_type, bool(overrides),
                                             next(self._serials))
        name = literal_name(pattern)
        if name is None:
            self._by_regex[pattern] = user
        else:
            self._by_name.setdefault(name, []).append(user)
        self._changed()
        return matrix_type

    def unregister(self, pattern: str) -> None:
        """Drop the registration of ``pattern`` (as anchored), if there is one."""
        user = self._all.pop(pattern, None)
        if user is None:
            return
        self._changed()
        if self._by_regex.pop(pattern, None) is None:
            name = literal_name(pattern)
            assert name is not None  # a pattern not kept by regex is kept by its plain name
            self._by_name[name].remove(user)
            if not self._by_name[name]:
                del self._by_name[name]

    def clear(self) -> None:
        for registrations in (self._all, self._by_name, self._by_regex):
            registrations.clear()
        self._changed()

    def types(self) -> List[UserType]:
        """The registered user types, newest first."""
        return list(reversed(self._all.values()))

    def newest(self) -> Optional[UserType]:
        """The registration made last, or None."""
        return next(reversed(self._all.values()), None)

    def match(self, name: str, in_catalog: bool) -> Optional[UserType]:
        """The newest registration for ``name`` (for a catalog type: one with
        --override-catalog), or None; names longer than USER_NAME_LIMIT match none."""
        if len(name) > USER_NAME_LIMIT:
            return None
        named = self._by_name.get(name)
        by_name = named[-1] if named and (named[-1].overrides or not in_catalog) else None
        for user in reversed(self._by_regex.values()):
            if by_name is not None and user.serial < by_name.serial:
                break
            if (user.overrides or not in_catalog) and user.regex.fullmatch(name):
                return user
        return by_name


REGISTER_KINDS = (MATRIX, "basis-origin", QUATERNION, TRS, PLANAR)
_KIND_MEMBERS = {MATRIX: (), "basis-origin": ("basis", "origin"), QUATERNION: ("w", "x", "y", "z"),
                 TRS: ("translation", "rotation", "scale"), PLANAR: ()}


def user_matrix_type(layout: str, scalar: str, offset: int, shape: Sequence[int], kind: str,
                     stride: Optional[int], components: str,
                     members: Dict[str, str]) -> MatrixType:
    """The MatrixType a ``matrix register`` line describes (see register_user_type)."""
    offset, shape = _checked_options(scalar, offset, shape, kind, stride, components, members)
    layout = normalize_layout(layout)
    size = SCALAR_SIZES[scalar]
    if kind == MATRIX:
        if stride is None:
            return MatrixType(USER_FAMILY, scalar, shape, layout, offset)
        steps = (size, int(stride)) if layout == COLUMN_MAJOR else (int(stride), size)
        return strided(USER_FAMILY, scalar, shape, layout, steps[0], steps[1], offset)
    if kind == PLANAR:
        return MatrixType(USER_FAMILY, scalar, None, COLUMN_MAJOR, offset, PLANAR,
                          planar_elements(scalar, shape[0], layout, offset))
    if kind == QUATERNION and not members:
        return MatrixType(USER_FAMILY, scalar, None, COLUMN_MAJOR, offset, QUATERNION,
                          quaternion_elements(components, scalar, offset))
    missing = [name for name in _KIND_MEMBERS[kind] if name not in members]
    if missing:
        raise ValueError("kind %s needs --%s NAME" % (kind, missing[0]))
    return MatrixType(USER_FAMILY, scalar, (3, 4) if kind == "basis-origin" else None,
                      ROW_MAJOR if kind == "basis-origin" else COLUMN_MAJOR, 0,
                      MATRIX if kind == "basis-origin" else kind, None,
                      _user_members(kind, members, size, scalar, components, stride))


def _checked_options(scalar, offset, shape, kind, stride, components, members):
    """(offset, shape) of a registration's options, checked; ValueError says what is wrong."""
    if scalar not in SCALAR_SIZES:
        raise ValueError("unknown scalar %r (expected float or double)" % (scalar,))
    offset = int(offset)
    if offset < 0:
        raise ValueError("offset must be >= 0, got %d" % offset)
    if kind not in REGISTER_KINDS:
        raise ValueError("unknown kind %r (one of %s)" % (kind, ", ".join(REGISTER_KINDS)))
    if components not in ("xyzw", "wxyz"):
        raise ValueError("components must be xyzw or wxyz, got %r" % (components,))
    shape = tuple(shape)
    if kind == PLANAR and shape == (4, 4):  # the option's default: the 2D affine's six
        shape = (2, 3)
    if shape not in ((2, 3), (3, 3)) if kind == PLANAR else shape not in SHAPE_COUNTS:
        raise ValueError("unknown shape %s (expected %s)" % (
            "x".join(map(str, shape)), "2x3 or 3x3" if kind == PLANAR else "4x4, 3x4 or 3x3"))
    unknown = sorted(set(members) - set(_KIND_MEMBERS[kind]))
    if unknown:
        raise ValueError("kind %s has no member %s" % (kind, unknown[0]))
    size = SCALAR_SIZES[scalar]
    if stride is not None and (int(stride) < size or int(stride) % size):
        raise ValueError("stride must be a positive multiple of %d bytes, got %s" % (size, stride))
    return offset, shape


def _user_members(kind, members, size, scalar, components, stride):
    """(member path, bytes after it) per scalar of a quaternion, TRS or basis-origin kind."""
    if kind == QUATERNION:
        return tuple((members[name], 0) for name in "wxyz")
    if kind == TRS:
        rotation = quaternion_elements(components, scalar)
        return tuple((members["translation"], i * size) for i in range(3)) + \
            tuple((members["rotation"], extra) for extra in rotation) + \
            tuple((members["scale"], i * size) for i in range(3))
    # basis-origin: a 3x4 row-major matrix, basis rows ``stride`` apart, the origin elsewhere
    row_stride = int(stride) if stride is not None else 3 * size
    return tuple((members["basis"], r * row_stride + c * size) if c < 3
                 else (members["origin"], r * size) for r in range(3) for c in range(4))


# a name: word characters, ::, <>, commas, spaces, & and escaped punctuation (\*, \.)
_LITERAL_NAME = re.compile(r"\^((?:[\w:<>, &]|\\[^\w])+)\$")


def literal_name(pattern: str) -> Optional[str]:
    """The one type name an anchored ``pattern`` matches when it is a plain name, else None."""
    if pattern.startswith("^(?:") and pattern.endswith(")$"):
        pattern = "^" + pattern[4:-2] + "$"
    match = _LITERAL_NAME.fullmatch(pattern)
    return re.sub(r"\\(.)", r"\1", match.group(1)) if match else None



REGISTRATIONS = Registrations()
