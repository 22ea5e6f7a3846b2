"""The kinds of result a decomposition has, and where a non-finite input went bad.

Apart from ``decomposition`` so that ``formatting`` can name them without
importing the decomposer that, in turn, formats its results.
"""

from __future__ import annotations

from .layout import memory_index

TYPE_CHECKING = False  # typing for the type checker only (see layout)
if TYPE_CHECKING:
    from typing import List, Optional, Sequence, Tuple

    from .decomposition import Decomposition

AFFINE, DEGENERATE, PROJECTIVE, NON_FINITE = "affine", "degenerate", "projective", "non-finite"
# the flags a matrix reading has (the scan counts them; the JSON documents list them)
PERSPECTIVE, MIRRORED, SHEARED, NON_UNIFORM, GIMBAL = (
    "perspective", "mirrored", "sheared", "non-uniform-scale", "gimbal-lock")
FLAGS = (PERSPECTIVE, MIRRORED, SHEARED, NON_UNIFORM, GIMBAL)
FLAG_BITS = {name: 1 << bit for bit, name in enumerate(FLAGS)}
SHAPE_COUNTS = {(4, 4): 16, (3, 4): 12, (3, 3): 9}


def first_bad_element(result: Decomposition) -> Optional[Tuple[int, int, int, float]]:
    """(memory index, row, column, value) of the first non-finite number, or None."""
    if result.bad_element is None:
        return None
    count = SHAPE_COUNTS[result.shape]
    rows, columns = result.shape  # only the places stored: a 3x3's (0, 3) is memory's (1, 0)
    for row in range(rows):
        for column in range(columns):
            if memory_index(row, column, result.layout, count) == result.bad_element:
                return result.bad_element, row, column, result.matrix[row][column]
    return None


# -- one element, the pure-Python way ------------------------------------------------

def kind_and_flags(result: Decomposition) -> Tuple[str, List[str]]:
    """(kind, flag names) of one Decomposition -- the definitions the report counts."""
    found = []
    if result.kind == PROJECTIVE and result.projection is not None:
        found.append(PERSPECTIVE)
    if result.mirrored:
        found.append(MIRRORED)
    if result.shear is not None and any(result.shear):
        found.append(SHEARED)
    if result.kind == AFFINE and _non_uniform(result.scale, result.precision.tolerance):
        found.append(NON_UNIFORM)
    if result.gimbal_lock:
        found.append(GIMBAL)
    return result.kind, found


def _non_uniform(scale: Sequence[float], tolerance: float) -> bool:
    magnitudes = [abs(value) for value in scale]
    largest = max(magnitudes)
    return (largest - min(magnitudes)) / largest > tolerance
