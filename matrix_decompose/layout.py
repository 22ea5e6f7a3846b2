"""Memory layouts: how sixteen stored scalars map onto the canonical matrix.

The canonical matrix M acts on column vectors, p' = M . p, and is indexed
M[row][column].  Two layouts cover every library we know:

``column-major``
    M stored column by column; translation at flat indices 12, 13, 14.
    glm, OpenGL, Eigen's default, Qt -- and equally the memory image of the
    row-vector matrices of Direct3D, DirectXMath and Unreal stored row by
    row (their translation is "the first three values in the last row").
``row-major``
    M stored row by row; translation at flat indices 3, 7, 11.  Eigen's
    RowMajor option, C arrays ``m[row][col]`` used with column vectors.

Besides 4x4 (16 numbers) the layouts apply to 3x3 linear parts (9 numbers)
and to Eigen's AffineCompact 3x4 storage (12 numbers: three rows of M, the
bottom row (0, 0, 0, 1) implied).  Input is always in memory order.
"""

from __future__ import annotations

# typing is for the type checker only: the debuggers' Pythons never import it for this package
TYPE_CHECKING = False
if TYPE_CHECKING:
    from typing import Any, Iterable, List, Sequence

    # numbers as given: flat or nested (rows), in a list, a tuple, a numpy array or any
    # iterable of them -- read through float() (a numpy array through tolist())
    Numbers = Iterable[Any]
    # a matrix as rows (lists or tuples)
    Rows = Sequence[Sequence[float]]

COLUMN_MAJOR = "column-major"
ROW_MAJOR = "row-major"
LAYOUTS = (COLUMN_MAJOR, ROW_MAJOR)

_ALIASES = {
    "column-major": COLUMN_MAJOR, "column": COLUMN_MAJOR, "col": COLUMN_MAJOR,
    "colmajor": COLUMN_MAJOR, "col-major": COLUMN_MAJOR, "cm": COLUMN_MAJOR,
    "row-major": ROW_MAJOR, "row": ROW_MAJOR, "rowmajor": ROW_MAJOR, "rm": ROW_MAJOR,
}


def normalize_layout(name: object) -> str:
    """Return the canonical layout name for ``name``; raise ValueError if unknown."""
    try:
        return _ALIASES[str(name).strip().lower()]
    except KeyError:
        raise ValueError("unknown layout %r (expected column-major or row-major)" % (name,)) from None


def flatten(values: Numbers) -> List[float]:
    """Return the numbers of ``values`` (flat or nested, list, tuple or numpy array) as floats.

    numpy is never imported: arrays are read through ``tolist()``.
    """
    if hasattr(values, "tolist"):
        values = values.tolist()
    try:
        return [float(v) for v in values]
    except TypeError:
        pass
    flat: List[float] = []
    for item in values:
        if hasattr(item, "__iter__") and not isinstance(item, (str, bytes)):
            flat.extend(flatten(item))
        else:
            flat.append(float(item))
    return flat


def canonical_rows(flat: Sequence[float], layout: str) -> List[Sequence[float]]:
    """Return M as four rows of four floats from ``flat`` (9, 12 or 16 numbers) in ``layout``."""
    count = len(flat)
    if count == 16:
        if layout == COLUMN_MAJOR:
            return [[flat[c * 4 + r] for c in range(4)] for r in range(4)]
        return [flat[r * 4:r * 4 + 4] for r in range(4)]
    if count == 12:
        if layout == COLUMN_MAJOR:
            rows: List[Sequence[float]] = [[flat[c * 3 + r] for c in range(4)] for r in range(3)]
        else:
            rows = [flat[r * 4:r * 4 + 4] for r in range(3)]
        return rows + [[0.0, 0.0, 0.0, 1.0]]
    if count == 9:
        if layout == COLUMN_MAJOR:
            rows = [[flat[c * 3 + r] for c in range(3)] + [0.0] for r in range(3)]
        else:
            rows = [list(flat[r * 3:r * 3 + 3]) + [0.0] for r in range(3)]
        return rows + [[0.0, 0.0, 0.0, 1.0]]
    raise ValueError("expected 9, 12 or 16 numbers, got %d" % count)


def memory_order(rows: Rows, layout: str) -> List[float]:
    """Return the 16 numbers of the 4x4 ``rows`` in ``layout`` memory order."""
    if layout == COLUMN_MAJOR:
        return [rows[r][c] for c in range(4) for r in range(4)]
    return [rows[r][c] for r in range(4) for c in range(4)]


def memory_index(row: int, column: int, layout: str, count: int = 16) -> int:
    """Return the flat memory index of canonical element (row, column)."""
    height = 4 if count == 16 else 3
    width = 3 if count == 9 else 4
    if layout == COLUMN_MAJOR:
        return column * height + row
    return row * width + column
