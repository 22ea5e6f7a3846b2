"""matrix_decompose: take 4x4 transforms apart into translation, rotation and scale.

Pure Python, standard library only, valid Python 3.8+: it runs inside the
debuggers' own embedded Pythons.  See README.md for the conventions.
"""

from .decomposition import AFFINE, DEGENERATE, NON_FINITE, PROJECTIVE, Decomposition, compose, decompose
from .euler import CONVENTIONS, PROPER_EULER, TAIT_BRYAN
from .layout import COLUMN_MAJOR, LAYOUTS, ROW_MAJOR

__all__ = ["decompose", "compose", "Decomposition", "AFFINE", "DEGENERATE", "PROJECTIVE",
           "NON_FINITE", "CONVENTIONS", "TAIT_BRYAN", "PROPER_EULER", "COLUMN_MAJOR",
           "ROW_MAJOR", "LAYOUTS"]
