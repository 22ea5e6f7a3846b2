"""``matrix scan --json``: the element records of one chunk, in the columns a chunk line
carries (schema/matrix-scan.schema.json, ``matrix-scan/2``).

A chunk line gives the translations and scales of the elements whose index is a multiple of
``step`` as flat arrays (x, y, z of one element after another; ``null`` three times for an
element that has none), and every anomaly -- any kind but affine, any flag -- as its own
record with its index, kind, flags and parts.  With step 1 that is every element, in a tenth
of the bytes and of the time one object per element took; with ``--sample N`` the step is the
smallest that leaves at most N elements in the arrays, and the anomalies are still all there.

Elements arrive one by one (``single``: the pure-Python path, unreadable runs) or as numpy
blocks (``block``: the elements the vectorised path decided alone); ``columns`` puts them in
index order.
"""

from __future__ import annotations

from matrix_decompose.batch import FLAG_BITS, FLAGS
from matrix_decompose.decomposition import AFFINE

TYPE_CHECKING = False  # typing for the type checker only: the debuggers never import it for us
if TYPE_CHECKING:
    from typing import Any, Dict, List, Optional, Sequence, Tuple


def grid_slots(first: int, count: int, step: int) -> Tuple[int, int]:
    """(the first index of [first, first + count) that is a multiple of step, how many)."""
    start = -(-first // step) * step
    last = first + count - 1
    return start, (last - start) // step + 1 if start <= last else 0


_FLAG_NAMES = {}  # type: Dict[int, List[str]]  # flag bits -> names: a memo of the few combinations there are


def flag_names(bits: int) -> List[str]:
    names = _FLAG_NAMES.get(bits)
    if names is None:
        names = _FLAG_NAMES[bits] = [name for name in FLAGS if bits & FLAG_BITS[name]]
    return list(names)


class ChunkRecords:
    """The records of the chunk in hand.  ``step``: every step-th element's parts are kept
    (besides every anomaly's); ``has_translation``: False for 3x3 elements."""

    def __init__(self, step: int = 1, has_translation: bool = True) -> None:
        self.step, self.has_translation = step, has_translation
        self.singles = []  # type: List[Any]  # (index, kind, flags, parts: translation + scale, or None)
        self.blocks = []  # type: List[Any]  # (numpy, absolute indices, parts (6, k), flag bits) of affine ones
        self.count = 0
        self.first = None  # type: Optional[int]

    def __bool__(self) -> bool:
        return self.count > 0

    def clear(self) -> None:
        self.singles, self.blocks, self.count, self.first = [], [], 0, None

    def _seen(self, first, count):
        self.first = first if self.first is None else min(self.first, first)
        self.count += count

    def single(self, index: int, kind: str, flags: Sequence[str],
               parts: Optional[Sequence[float]]) -> None:
        self._seen(index, 1)
        self.singles.append((index, kind, list(flags), list(parts[:6]) if parts else None))

    def block(self, numpy: Any, indices: Any, parts: Any, bits: Any) -> None:
        if len(indices):
            self._seen(int(indices[0]), len(indices))
            self.blocks.append((numpy, indices, parts, bits))

    def columns(self) -> Dict[str, Any]:
        """{first, count, step, translations, scales, anomalies} of the chunk in hand."""
        first, count, step = self.first, self.count, self.step
        start, slots = grid_slots(first or 0, count, step)
        translations = [None] * (3 * slots)  # type: List[Any]
        scales = [None] * (3 * slots)  # type: List[Any]
        anomalies = []  # type: List[Dict[str, Any]]
        for numpy, indices, parts, bits in self.blocks:
            _block_columns(numpy, indices, parts, bits, start, step, translations, scales,
                           anomalies)
        for index, kind, flags, parts in self.singles:
            if parts is not None and index % step == 0:
                at = 3 * ((index - start) // step)
                translations[at:at + 3], scales[at:at + 3] = parts[:3], parts[3:6]
            if kind != AFFINE or flags:
                anomalies.append(_anomaly(index, kind, flags, parts))
        anomalies.sort(key=_index_of)
        if not self.has_translation:
            for anomaly in anomalies:
                anomaly["translation"] = None
        return {"first": first, "count": count, "step": step,
                "translations": translations if self.has_translation else None,
                "scales": scales, "anomalies": anomalies}


def _anomaly(index, kind, flags, parts):
    return {"index": index, "kind": kind, "flags": flags,
            "translation": list(parts[:3]) if parts else None,
            "scale": list(parts[3:6]) if parts else None}


def _index_of(anomaly):
    return anomaly["index"]


def _block_columns(np, indices, parts, bits, start, step, translations, scales, anomalies):
    """One numpy block's elements into the flat arrays and the anomalies."""
    on_grid = indices % step == 0 if step > 1 else np.ones(len(indices), dtype=bool)
    slots = (indices[on_grid] - start) // step
    if len(slots):
        values = parts[:, on_grid]
        if len(slots) == (slots[-1] - slots[0] + 1):  # a contiguous run: one slice
            low, high = 3 * int(slots[0]), 3 * (int(slots[-1]) + 1)
            translations[low:high] = values[:3].T.ravel().tolist()
            scales[low:high] = values[3:].T.ravel().tolist()
        else:
            for slot, t, s in zip(slots.tolist(), values[:3].T.tolist(), values[3:].T.tolist()):
                translations[3 * slot:3 * slot + 3], scales[3 * slot:3 * slot + 3] = t, s
    flagged = np.nonzero(bits)[0]
    for position in flagged.tolist():
        anomalies.append(_anomaly(int(indices[position]), AFFINE,
                                  flag_names(int(bits[position])), parts[:, position].tolist()))
