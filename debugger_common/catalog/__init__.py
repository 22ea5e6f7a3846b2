"""The catalog of transform types: which type names hold a transform, and where.

Debugger-neutral: both the GDB printers and the LLDB formatters ask it about
a type *name* (unqualified, typedefs stripped) and get back a MatrixType --
family, scalar type, kind, shape, memory layout and where the scalars are --
or None.  Its modules:

``model``      MatrixType and the kinds (where the numbers are, in which order);
``builtin``    the library types, grouped by family -- the one table to edit;
``registry``   user registrations (``matrix register``, ``.matrix-types``) and the
               caches they empty when they change;
``patterns``   the safety checks a user's regex passes before it runs;
``arrays``     plain C arrays and std::array, whose numbers decide their layout.

Families name the sub-printers a user can disable: those of the built-in
table, ``arrays`` and ``user``, read off the table (``FAMILIES``).  Each has
a default clip-space depth for projections (DEFAULT_DEPTH): Direct3D,
DirectXMath, Unreal and Irrlicht build [0, 1]-depth projections.  Lookups
are cached by name, so asking about every value a debugger prints stays a
dictionary hit.
"""

from __future__ import annotations

from .arrays import (ARRAY_CLASS_PATTERNS, ARRAY_FAMILY, ARRAY_MODES, ARRAY_PATTERNS,
                     ARRAY_RANK, ARRAY_SHAPES, array_layout, array_type, assumed_layout,
                     decayed_array_dimensions)
from .builtin import (BUILTIN, BUILTIN_PATTERNS, DECLARED_TABLE, GENERIC_NAME_FAMILY, GENERIC_PATTERNS,
                      PATTERN_FAMILIES, TABLE, TYPEDEF_PATTERNS, TYPEDEF_TABLE, TYPEDEFS,
                      base_name, template_arguments)
from .model import (AXIS_ANGLE, DEFAULT_DEPTH, Declared, DUAL_QUATERNION, DYNAMIC, INCOMPLETE, MATRIX,
                    PLANAR, QUATERNION, RIGID, ROTATOR, SINE_COSINE,
                    SCALAR_SIZES, TRS, UNRESOLVED, MatrixType, grid, incomplete,
                    missing_member, quaternion_elements, resolve, unresolved)
from .patterns import PATTERN_LIMIT, USER_NAME_LIMIT, anchored, check_pattern, compile_pattern
from .registry import (REGISTER_KINDS, REGISTRATIONS, USER_FAMILY, CatalogCache, UserType,
                       literal_name, user_matrix_type)

# types read by their structure alone (debugger_common.structure)
STRUCTURE_FAMILY = "structure"
# every family a MatrixType may name, in the table's order: one sub-printer each
FAMILIES = tuple(TABLE) + tuple(family for family in TYPEDEF_TABLE if family not in TABLE) + \
    tuple(family for family in (ARRAY_FAMILY, STRUCTURE_FAMILY, USER_FAMILY)
          if family not in TABLE)

register_user_type = REGISTRATIONS.register
unregister_user_type = REGISTRATIONS.unregister
clear_user_types = REGISTRATIONS.clear
user_types = REGISTRATIONS.types
newest_user_type = REGISTRATIONS.newest

TYPE_CHECKING = False  # typing for the type checker only (see model)
if TYPE_CHECKING:
    from typing import List, Optional, Pattern

_classified = REGISTRATIONS.cache()  # (name, size) -> MatrixType or None


def classify(name: str, size: Optional[int] = None) -> Optional[MatrixType]:
    """Return the MatrixType for a type ``name`` (unqualified, typedefs stripped), or None.

    ``size`` is the type's size in bytes where known; it settles types whose
    scalar differs between library versions.  Never raises.

    >>> classify("glm::mat<4, 4, float, (glm::qualifier)0>", 64)[:4]
    ('glm', 'float', (4, 4), 'column-major')
    >>> classify("btQuaternion", 32).scalar, classify("NoSuchType") is None
    ('double', True)
    """
    key = (name, size)
    try:
        return _classified[key]
    except KeyError:
        pass
    except TypeError:
        return None
    found = None
    if isinstance(name, str):
        found = _builtin(name, size)
        user = REGISTRATIONS.match(name, found is not None)
        if user is not None:
            found = user.matrix_type
    _classified[key] = found
    return found


def _builtin(name: str, size: Optional[int]) -> Optional[MatrixType]:
    """The built-in table's MatrixType for ``name``, registrations aside, or None."""
    entry = BUILTIN.get(base_name(name).strip())
    if entry is None:
        return None
    family, classifier = entry
    try:
        found = classifier(template_arguments(name), size)
    except Exception:  # a name we cannot parse is not a matrix
        return None
    return found._replace(family=family) if found is not None else None


def declared(name: str) -> Optional[MatrixType]:
    """The MatrixType of a type the debug info has by name only (size 0, no members), or None.

    A catalog type whose layout its library fixes (builtin.DECLARED_TABLE) is read by the
    catalog's layout: the MatrixType its entry gives for the catalog's size, with
    ``declared`` saying so (an adapter reads that many bytes at the value's address, once
    Declared.trusted says the library is the process's).  Any other catalog or registered
    name is the ``incomplete`` marker type; other names None.

    >>> declared("osg::Matrixf").declared, declared("glm::qua<float, (glm::qualifier)0>").kind
    (Declared(size=64, libraries=('libosg.so',)), 'incomplete')
    """
    size = _declared_size(name)
    found = classify(name, size[0] if size is not None else None)
    if found is None:
        return None
    if size is None or found.family == USER_FAMILY or found.members is not None or \
            found.pointer is not None or found.kind == DYNAMIC:
        return incomplete(found)
    return found._replace(declared=Declared(*size))


def _declared_size(name: str) -> Optional[tuple]:
    """(byte size, libraries) of ``name`` from builtin.DECLARED_TABLE, or None."""
    size = DECLARED_TABLE.get(base_name(name).strip())
    try:
        return size(template_arguments(name)) if size is not None else None
    except Exception:  # a name we cannot parse has no fixed layout
        return None


def builtin_family(name: Optional[str], size: Optional[int] = None) -> Optional[str]:
    """The catalog family that reads the type ``name`` (a typedef name of TYPEDEFS too),
    registrations aside; None for a name the catalog does not read (or no name, None).

    >>> builtin_family("Eigen::Matrix<float, 4, 4, 0, 4, 4>", 64), builtin_family("Hold1")
    ('eigen', None)
    """
    if not isinstance(name, str):
        return None
    found = _builtin(name, size)
    if found is not None:
        return found.family
    entry = TYPEDEFS.get(name)
    return entry[0] if entry is not None else None


# the byte sizes a catalog type without template arguments may have (its scalar follows)
_SOME_SIZES = (None,) + tuple(range(8, 257, 8))


def builtin_families_matching(regex: Pattern[str]) -> List[str]:
    """The families, in FAMILIES order, of catalog names the compiled ``regex`` matches
    whole, as far as names alone tell: a name the catalog reads without template arguments
    (``D3DXMATRIX``, a typedef name), or any instantiation of a template (``glm::mat<>``
    stands for them: ``^glm::.*$`` matches, ``^glm::mat$`` does not)."""
    found = set()
    for table in (BUILTIN, TYPEDEFS):
        for base, entry in table.items():
            if regex.fullmatch(base + "<>") or (regex.fullmatch(base) and any(
                    builtin_family(base, size) for size in _SOME_SIZES)):
                found.add(entry[0])
    return [family for family in FAMILIES if family in found]


def classify_typedef(name: str, size: int,
                     underlying: Optional[MatrixType] = None) -> Optional[MatrixType]:
    """The MatrixType a typedef's own name tells, or None (the type it names decides).

    Asked before the typedef is stripped: a TYPEDEFS entry (cglm's ``versor``, ODE's
    ``dMatrix3``), a built-in name when the type it names is none, or a user registration
    of the typedef's name (``matrix register ^dMatrix4$ ...``).  ``underlying`` is the
    MatrixType of the type the typedef names, if any: a registration shadows a catalog type
    there, or a TYPEDEFS entry, only with --override-catalog, as for a type's own name.

    >>> classify_typedef("versor", 16).family, classify_typedef("NoSuchName", 16) is None
    ('cglm', True)
    """
    entry = TYPEDEFS.get(name)
    found = entry[1](size) if entry is not None else None
    if found is not None:
        found = found._replace(family=entry[0])
    elif underlying is None:  # a struct known by its typedef's name (C's typedef struct {...} T)
        found = _builtin(name, size)
    in_catalog = found is not None or (underlying is not None and
                                       underlying.family not in _READ_WITHOUT_ENTRY)
    user = REGISTRATIONS.match(name, in_catalog)
    return user.matrix_type if user is not None else found


# families whose types no catalog entry names (plain arrays, structure, registrations): a
# registration of a typedef's name is read instead of them
_READ_WITHOUT_ENTRY = (ARRAY_FAMILY, STRUCTURE_FAMILY, USER_FAMILY)


__all__ = [
    "ARRAY_CLASS_PATTERNS", "ARRAY_FAMILY", "ARRAY_MODES", "ARRAY_PATTERNS", "ARRAY_RANK",
    "ARRAY_SHAPES", "BUILTIN", "BUILTIN_PATTERNS", "CatalogCache", "DEFAULT_DEPTH",
    "AXIS_ANGLE", "DUAL_QUATERNION", "DYNAMIC", "FAMILIES", "GENERIC_NAME_FAMILY", "GENERIC_PATTERNS",
    "INCOMPLETE", "MATRIX", "MatrixType", "PATTERN_FAMILIES", "PATTERN_LIMIT", "PLANAR",
    "QUATERNION", "REGISTER_KINDS", "RIGID", "REGISTRATIONS", "SINE_COSINE", "ROTATOR", "SCALAR_SIZES",
    "STRUCTURE_FAMILY", "TABLE", "TRS", "TYPEDEF_PATTERNS", "TYPEDEF_TABLE", "TYPEDEFS",
    "UNRESOLVED", "USER_FAMILY", "USER_NAME_LIMIT", "UserType", "anchored", "array_layout",
    "array_type", "assumed_layout", "base_name", "builtin_families_matching", "builtin_family",
    "Declared", "check_pattern", "classify", "classify_typedef", "declared", "clear_user_types",
    "compile_pattern",
    "decayed_array_dimensions", "grid", "incomplete", "literal_name", "missing_member",
    "newest_user_type", "quaternion_elements", "register_user_type", "resolve",
    "template_arguments", "unregister_user_type", "unresolved", "user_matrix_type", "user_types",
]
