"""What the readings of the other kinds (quaternions, TRS structs, 2D transforms) share."""

from .decomposition import PRECISIONS


class Reading:
    """A mixin for a reading that names its data's ``dtype``: ``precision``, that dtype's."""

    __slots__ = ()

    @property
    def precision(self):
        return PRECISIONS[self.dtype]
