"""The kinds of result a decomposition has, and where a non-finite input went bad.

Apart from ``decomposition`` so that ``formatting`` can name them without
importing the decomposer that, in turn, formats its results.
"""

from .layout import memory_index

AFFINE, DEGENERATE, PROJECTIVE, NON_FINITE = "affine", "degenerate", "projective", "non-finite"
SHAPE_COUNTS = {(4, 4): 16, (3, 4): 12, (3, 3): 9}


def first_bad_element(result):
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
