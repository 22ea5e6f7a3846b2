"""What the readings of the other kinds (quaternions, TRS structs, 2D transforms) share."""

from __future__ import annotations

from .decomposition import PRECISIONS

TYPE_CHECKING = False  # typing for the type checker only (see layout)
if TYPE_CHECKING:
    from .decomposition import Precision


class Reading:
    """A mixin for a reading that names its data's ``dtype``: ``precision``, that dtype's."""

    __slots__ = ()
    dtype: str  # the reading's own field (annotation only: no attribute here)

    @property
    def precision(self) -> Precision:
        return PRECISIONS[self.dtype]
