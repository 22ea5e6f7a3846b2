"""``matrix scan``: many matrices at once -- counts, anomalies, ranges.

The adapters find where the elements are (data address, element count,
element stride, the matrix's offset inside an element) and hand over a
``read(address, size) -> bytes`` function; everything else is here: reading
in chunks of whole remote packets (``Pace``), finding unreadable stretches, taking
every element apart, counting kinds and flags, keeping the first few
indices of each anomaly with their summaries, and the report text.

Two paths give the same answer.  With numpy (imported only by
``matrix_decompose.batch``, guarded) a chunk is decoded with strided views
and taken apart by ``decompose_batch``,
a vectorised copy of ``decomposition.decompose`` for the well-conditioned
majority.  Every element for which any of decompose's decisions (bottom
row, zero scale, zero shear, mirror, gimbal lock, uniform scale) lies
within a factor ``MARGIN`` of its threshold, or that is non-affine, is
handed to the pure-Python ``decompose`` itself, so decisions near a
tolerance are always decompose's own.  Without numpy every element goes
through ``decompose``.  Elements whose type has no canonical index map
(a kind the vectorised path does not know) also go through ``decompose``
(``readout.decompose_data``), so any type the catalog and the adapter can
take apart can be scanned.
"""

from __future__ import annotations

import json
import math
import struct
import time

from matrix_decompose.batch import FLAGS, decompose_batch, kind_and_flags, numpy_or_reason
from matrix_decompose.document import json_ready
from matrix_decompose.decomposition import AFFINE, DEGENERATE, NON_FINITE, PROJECTIVE
from matrix_decompose.formatting import degree_sign, summary, triple
from matrix_decompose.layout import canonical_rows, normalize_layout

from . import catalog
from .catalog import array_layout
from .commands import UsageError, option_value
from .readout import ascii_output, decompose_data, error_text, marker, unpack
from .scan_records import ChunkRecords, flag_names

TYPE_CHECKING = False  # typing for the type checker only: the debuggers never import it for us
if TYPE_CHECKING:
    from typing import Any, Callable, Dict, Iterable, List, Optional, Sequence, Tuple, Union

    from .catalog import MatrixType
    from .settings import Settings

    # process memory or a value's own bytes: bytes (LLDB, reader_over), a memoryview (GDB)
    Buffer = Union[bytes, memoryview]
    # ``read(address, size)``: the bytes there; raises where they cannot be read
    Read = Callable[[int, int], Buffer]
    # kinds, flags, examples' lengths, listing's length, low, high, done, unlisted
    Checkpoint = Tuple[Dict[str, int], Dict[str, int], Dict[str, int], int, List[float],
                       List[float], int, int]

CHUNK_ELEMENTS = 16384          # elements per chunk: numpy's temporaries, progress, Ctrl-C
# Over the remote protocol a read is split into packets: LLDB 16 and 23 put 131002 bytes of
# memory in one `x` packet (a stub's PacketSize, at most 128 KiB, less 70; lldb-server and
# gdbserver both offer 128 KiB or more), GDB 13 and 18 half that, 65551, in an `m` or `x`
# packet (gdbserver's PacketSize 0x2001f, halved for hex).  A read of whole payloads fills
# every packet (measured: 1 MiB took LLDB 9 packets, 8 payloads take 8; GDB 16 either way).
READ_PAYLOAD = 131002
READ_PACKETS = 8                # payloads in the largest single read (1 048 016 bytes)
SLOW_READ = 0.25                # seconds: a read slower than this halves the next reads
MAX_ELEMENTS = 1 << 32          # more than this is garbage, not a container
MAX_BYTES = 1 << 40
PROGRESS_AFTER = 1.0            # seconds before the first progress line
MAX_LISTED = 1000000            # --list shows at most this many elements

# where the standard libraries keep a container's elements, as member paths
VECTOR_MEMBERS = ((("_M_impl", "_M_start"), ("_M_impl", "_M_finish")),  # libstdc++
                  (("__begin_",), ("__end_",)))                          # libc++
ARRAY_MEMBERS = ("_M_elems", "__elems_")                                 # std::array

UNREADABLE = "unreadable"
KINDS = (AFFINE, DEGENERATE, PROJECTIVE, NON_FINITE, UNREADABLE)
ANOMALIES = (NON_FINITE, UNREADABLE, DEGENERATE, PROJECTIVE) + FLAGS
LIST_CHOICES = KINDS + FLAGS + ("all",)



class Garbage(ValueError):
    """The container's own numbers say it is no container; the message is the marker text."""


class Lost(Exception):
    """The session is gone (a closed connection, an exited process): the scan stops there,
    keeping what it scanned; the message is the debugger's own words."""


def watching(read: Read, lost: Callable[[Exception], Optional[str]]) -> Read:
    """``read`` that, where it fails, asks ``lost(error)`` whether the session is gone: a
    message (raised as Lost) or None; then whether the last address that read still reads:
    where it does not, the process stopped answering (it exited, or was killed, under a
    server that stays: gdbserver keeps answering `E01`), raised as Lost; else the memory
    is unreadable and the error goes on."""
    last = []  # type: List[int]  # the address of the last read that succeeded

    def watched(address, size):
        try:
            data = read(address, size)
        except (KeyboardInterrupt, Lost):
            raise
        except Exception as error:
            message = lost(error) or _stopped_answering(read, last)
            if message:
                raise Lost(message) from None
            raise
        last[:] = [address]
        return data
    return watched


def _stopped_answering(read, last):
    """The Lost message when the address in ``last`` (which read before) no longer reads."""
    if not last:
        return None
    try:
        read(last[0], 1)
    except (KeyboardInterrupt, Lost):
        raise
    except Exception as error:
        return "memory that read before no longer reads (%s): the process exited or its " \
            "server lost it" % error_text(error)
    return None


def reader_over(data: Buffer) -> Tuple[int, Read]:
    """(address, read) over a value's own bytes (a history value not in memory), based at a
    non-zero address so that the null-pointer check does not fire."""
    base = 0x1000

    def read(address, size):
        start = address - base
        if start < 0 or start + size > len(data):
            raise ValueError("outside the value")
        return data[start:start + size]
    return base, read


def check_container(address: int, count: int, stride: int) -> None:
    """Raise Garbage for a null data pointer, a negative or implausible size."""
    if count < 0:
        raise Garbage("begin is after end (%d elements)" % count)
    if count > MAX_ELEMENTS or count * stride > MAX_BYTES:
        raise Garbage("size %d is not plausible (%d bytes)" % (count, count * stride))
    if count and not address:
        raise Garbage("null data pointer with %d elements" % count)
    if stride <= 0:
        raise Garbage("element size %d" % stride)


# -- where the 16 canonical numbers come from ------------------------------------

def canonical_map(count: int, layout: str) -> Optional[List[Union[int, float]]]:
    """For the 16 entries of canonical M in column-major order (M[r][c] at c*4 + r):
    the memory index of the stored number, or a float constant; None if unknown.

    Derived from ``layout.canonical_rows`` itself, so it follows whatever
    shapes and layouts the core knows.
    """
    class Slot(int):
        pass
    try:
        rows = canonical_rows([Slot(index) for index in range(count)], layout)
    except (ValueError, TypeError):
        return None
    found = []
    for column in range(4):
        for row in range(4):
            entry = rows[row][column]
            found.append(int(entry) if isinstance(entry, Slot) else float(entry))
    return found


def scalar_offsets(matrix_type: MatrixType) -> List[int]:
    """Byte offsets, from the matrix value's start, of its stored numbers in memory order
    (the order ``readout.unpack`` gives them in)."""
    if matrix_type.elements is not None:
        return list(matrix_type.elements)
    size = catalog.SCALAR_SIZES[matrix_type.scalar]
    return [matrix_type.offset + index * size for index in range(matrix_type.count)]


# -- the scan ---------------------------------------------------------------------------

class Scan:
    """Counts, first indices and ranges of everything scanned so far."""

    def __init__(self, total: int, limit: int, listed: Optional[str], precision: int,
                 ascii: bool) -> None:
        self.total, self.limit, self.listed = total, limit, listed
        self.precision, self.ascii = precision, ascii
        self.done = 0
        self.kinds = dict.fromkeys(KINDS, 0)
        self.flags = dict.fromkeys(FLAGS, 0)
        # name -> [(index, text)]
        self.examples = {name: [] for name in ANOMALIES}  # type: Dict[str, List[Tuple[int, str]]]
        self.listing = []  # type: List[Tuple[int, str]]  # (index, text) for --list
        self.unlisted = 0  # what --list matched beyond MAX_LISTED
        self.low = [math.inf] * 9   # translation, scale, rotation: min of each component
        self.high = [-math.inf] * 9
        self.interrupted = False
        # the debugger's words when the session was lost mid-scan
        self.lost = None  # type: Optional[str]
        self.notes = []  # type: List[str]  # one-line notes under the header (no numpy)
        self.engine = None  # type: Optional[str]  # "numpy 1.24.2" when the numpy path ran
        self.layout = None  # type: Optional[str]  # the layout the elements were read in
        self.plain = False   # plain arrays: the layout was decided from their numbers
        # --json: the ChunkRecords of the chunk in hand (else None)
        self.records = None  # type: Optional[ChunkRecords]
        self.float32 = False  # float32 elements: records' numbers rounded to float32

    def record(self, index: int, kind: str, flag_names: Sequence[str],
               parts: Optional[Sequence[float]]) -> None:
        """--json: one element's record (see schema/matrix-scan.schema.json); ``parts``:
        translation and scale (and more), or None."""
        if self.records is not None:
            if parts is not None and self.float32:
                parts = [_as_float32(value) for value in parts[:6]]
            self.records.single(index, kind, flag_names, parts)

    def add(self, index: int, kind: str, flag_names: Sequence[str],
            parts: Optional[Sequence[float]], text_of: Callable[[], str]) -> None:
        """One element; ``text_of()`` gives its summary, asked only when it is shown."""
        text = None
        shown = self.listed == "all" or self.listed == kind or self.listed in flag_names
        if kind in self.examples and self.kinds[kind] < self.limit:
            text = text_of()
            self.examples[kind].append((index, text))
        self.kinds[kind] += 1
        for name in flag_names:
            if self.flags[name] < self.limit:
                text = text or text_of()
                self.examples[name].append((index, text))
            self.flags[name] += 1
        if shown:
            self._list(index, text, text_of)
        if self.records is not None:
            self.record(index, kind, flag_names, parts)
        if parts is not None:
            low, high = self.low, self.high
            for position, value in enumerate(parts):
                if value < low[position]:
                    low[position] = value
                if value > high[position]:
                    high[position] = value

    def add_flags(self, index: int, flag_names: Sequence[str], text_of: Callable[[], str]
                  ) -> None:
        """An element already counted as affine, its parts already in the ranges."""
        text = None
        for name in flag_names:
            if self.flags[name] < self.limit:
                text = text or text_of()
                self.examples[name].append((index, text))
            self.flags[name] += 1
        if self.listed in ("all", AFFINE) or self.listed in flag_names:
            self._list(index, text, text_of)

    def _list(self, index, text, text_of):
        if len(self.listing) < MAX_LISTED:
            self.listing.append((index, text or text_of()))
        else:
            self.unlisted += 1

    def checkpoint(self) -> Checkpoint:
        return (dict(self.kinds), dict(self.flags),
                {name: len(found) for name, found in self.examples.items()},
                len(self.listing), list(self.low), list(self.high), self.done, self.unlisted)

    def restore(self, saved: Checkpoint) -> None:
        """Back to a checkpoint: a chunk that Ctrl-C cut short is not counted at all."""
        if self.records is not None:
            self.records.clear()
        (self.kinds, self.flags, lengths, listed, self.low, self.high, self.done,
         self.unlisted) = saved
        for name, length in lengths.items():
            del self.examples[name][length:]
        del self.listing[listed:]

    def add_run(self, index: int, count: int, kind: str, text_of: Callable[[int], str]
                ) -> None:
        """``count`` elements of ``kind`` with no flags and no parts from ``index`` on."""
        room = MAX_LISTED - len(self.listing) if self.listed in ("all", kind) else 0
        shown = min(count, max(0, self.limit - self.kinds[kind], room))
        if self.records is not None:  # each element its record, even those not shown
            shown = count
        for position in range(index, index + shown):
            self.add(position, kind, (), None,  # mypy infers no lambda with a default:
                     lambda position=position: text_of(position))  # type: ignore[misc]
        self.kinds[kind] += count - shown
        if self.listed in ("all", kind):
            self.unlisted += count - shown


class Pace:
    """How many elements the next read takes: whole packets' worth (``READ_PAYLOAD`` bytes
    each) of ``stride``-apart elements ``span`` bytes long, never more than CHUNK_ELEMENTS.

    It starts at one packet and doubles after each read faster than SLOW_READ / 4, up to
    READ_PACKETS; a read slower than SLOW_READ halves it again, down to one packet: on a
    slow link progress still shows every second and Ctrl-C stops the scan soon, and the
    packets stay full."""

    def __init__(self, span: int, stride: int, packets: int = 1) -> None:
        self.span, self.stride, self.packets = span, stride, packets

    def elements(self) -> int:
        return max(1, min(CHUNK_ELEMENTS,
                          (self.packets * READ_PAYLOAD - self.span) // self.stride + 1))

    def took(self, seconds: float) -> None:
        if seconds > SLOW_READ:
            self.packets = max(1, self.packets // 2)
        elif seconds < SLOW_READ / 4:
            self.packets = min(READ_PACKETS, self.packets * 2)


class _Progress:
    """Calls ``progress(done, total)`` once the scan has run PROGRESS_AFTER seconds, then at
    most once every PROGRESS_AFTER seconds, never after the last element."""

    def __init__(self, progress: Optional[Callable[[int, int], object]],
                 clock: Callable[[], float]) -> None:
        self.progress, self.clock = progress, clock
        self.started = self.last = clock()

    def after(self, done: int, total: int) -> None:
        now = self.clock()
        if self.progress is not None and now - self.started > PROGRESS_AFTER and \
                now - self.last > PROGRESS_AFTER and done < total:
            self.last = now
            self.progress(done, total)


def scan(matrix_type: MatrixType, read: Read, address: int, count: int, stride: int,
         settings: Settings, limit: int = 5, listed: Optional[str] = None,
         layout: Optional[str] = None, use_numpy: bool = True,
         progress: Optional[Callable[[int, int], object]] = None,
         interrupted: Optional[Callable[[], bool]] = None,
         clock: Callable[[], float] = time.monotonic,
         on_chunk: Optional[Callable[[Scan, Dict[str, Any]], object]] = None,
         sample: Optional[int] = None) -> Scan:
    """Scan ``count`` matrices of ``matrix_type``, the first at ``address``, ``stride`` apart.

    ``read(address, size)`` returns bytes or raises (unreadable memory);
    KeyboardInterrupt from it, or ``interrupted()`` returning True between
    chunks, ends the scan keeping what was scanned; so does Lost from it (the
    session is gone), whose message the report gives.  ``layout`` is the
    layout of plain arrays (None: the first element that fits decides).
    ``on_chunk(result, columns)``, when given, gets each chunk's element records (at most
    CHUNK_ELEMENTS, ``ChunkRecords.columns``) once the chunk is counted (``matrix scan
    --json``); ``sample`` N: the records give the parts of every k-th element only, the
    smallest k that leaves at most N (and still every anomaly's).
    Raises Garbage for a container that cannot be one.  Returns a Scan.
    """
    check_container(address, count, stride)
    numpy, reason = numpy_or_reason() if use_numpy else (None, "switched off")
    result = _new_scan(matrix_type, count, limit, listed, settings, numpy, reason,
                       on_chunk is not None, sample_step(count, sample))
    span = matrix_type.bytes_needed
    pace, progressed = Pace(span, stride), _Progress(progress, clock)
    state = {"layout": layout if matrix_type.layout is None else matrix_type.layout
             }  # type: Dict[str, Optional[str]]
    index, saved = 0, result.checkpoint()
    try:
        while index < count:
            saved = result.checkpoint()
            if interrupted is not None and interrupted():
                raise KeyboardInterrupt
            n = min(pace.elements(), count - index)
            start = address + index * stride
            before = clock()
            data = _read(read, start, (n - 1) * stride + span)
            pace.took(clock() - before)
            if data is None:
                after = _around_unreadable(result, matrix_type, state, settings, numpy, read,
                                           address, index, n, count, stride,
                                           n if on_chunk is not None else None)
                if after == index:  # it read this time
                    continue
                index = result.done = after
                _hand_over(result, on_chunk)
                continue
            _chunk(result, matrix_type, state, settings, numpy, index, n, data, stride)
            index += n
            result.done = index
            _hand_over(result, on_chunk)
            progressed.after(index, count)
    except KeyboardInterrupt:
        result.restore(saved)
        result.interrupted = True
    except Lost as error:
        result.restore(saved)
        result.lost = str(error) or "the session is gone"
    result.layout = state["layout"]
    result.plain = matrix_type.layout is None
    return result


def sample_step(count: int, sample: Optional[int]) -> int:
    """The step k of a sample of at most ``sample`` of ``count`` elements (1: all of them)."""
    return max(1, -(-count // sample)) if sample else 1


def _new_scan(matrix_type, count, limit, listed, settings, numpy, reason, with_records, step):
    """The empty Scan, with the engine it will use said (and where its records go)."""
    result = Scan(count, limit, listed, settings.precision, ascii_output(settings))
    if with_records:
        result.records = ChunkRecords(step, matrix_type.kind != catalog.MATRIX or
                                      matrix_type.shape != (3, 3))
        result.float32 = matrix_type.scalar == "float"
    if numpy is not None:
        result.engine = "numpy " + numpy.__version__
    else:
        result.notes.append("numpy is not importable in this debugger's Python (%s): "
                            "pure-Python scan" % reason)
    return result


def _around_unreadable(result, matrix_type, state, settings, numpy, read, address, index, n,
                       count, stride, per_chunk):
    """A chunk of ``n`` elements from ``index`` that could not be read whole: its readable
    start scanned, then the run of unreadable elements after it counted (at most the rest of
    one chunk when records are kept: ``per_chunk``); the index after them."""
    span = matrix_type.bytes_needed
    start = address + index * stride
    readable = _readable_prefix(read, start, n, stride, span)
    if readable == n:  # it read this time
        return index
    if readable:
        _chunk(result, matrix_type, state, settings, numpy, index, readable,
               _read(read, start, (readable - 1) * stride + span), stride)
        index += readable
    bad = _unreadable_run(read, address, index, count, stride, span)
    if per_chunk is not None:  # records: one chunk's worth at a time
        bad = min(bad, per_chunk - readable)
    result.add_run(index, bad, UNREADABLE, lambda position: "cannot read %d bytes "
                   "at 0x%x" % (span, address + position * stride))
    return index + bad


_FLOAT32 = struct.Struct("=f")


def _as_float32(value):
    """The float32 nearest ``value`` (float32 data's parts carry no more), or ``value`` itself
    beyond float32's range."""
    try:
        return _FLOAT32.unpack(_FLOAT32.pack(value))[0]
    except (OverflowError, struct.error):
        return value


def _hand_over(result, on_chunk):
    """Give the chunk's records, in index order, to ``on_chunk``; start the next chunk's."""
    if on_chunk is not None and result.records:
        columns = result.records.columns()
        result.records.clear()
        on_chunk(result, columns)


def _read(read, address, size):
    try:
        data = read(address, size)
    except (KeyboardInterrupt, Lost):
        raise
    except Exception:
        return None
    return data if data is not None and len(data) >= size else None


def _readable_prefix(read, start, n, stride, span):
    """How many of the ``n`` elements from ``start`` can be read, by bisection."""
    low, high = 0, n  # the first low are readable; element high - 1 may not be
    while low < high:
        middle = (low + high + 1) // 2
        if _read(read, start, (middle - 1) * stride + span) is not None:
            low = middle
        else:
            high = middle - 1
    return low


def _unreadable_run(read, address, index, count, stride, span):
    """How many elements from ``index`` (which cannot be read) on are unreadable.

    Probes at doubling distances for a readable element, then bisects back:
    O(log count) reads even for a terabyte of garbage.
    """
    def readable(position):
        return _read(read, address + position * stride, span) is not None

    last_bad, step = index, 1
    while True:
        probe = min(index + step, count - 1)
        if probe <= last_bad:
            return count - index
        if readable(probe):
            break
        last_bad = probe
        step *= 2
    low, high = last_bad + 1, probe  # the first readable element is in [low, high]
    while low < high:
        middle = (low + high) // 2
        if readable(middle):
            high = middle
        else:
            low = middle + 1
    return low - index


def _count_sure(result, batch, n):
    """Count the elements of ``batch`` (of ``n``) numpy took apart for sure -- every one is
    affine, counted at once and taken one by one only when shown -- into the kinds and the
    ranges."""
    sure = batch.sure
    count = int(sure.sum())
    if not count:
        return
    result.kinds[AFFINE] += count
    every = count == n
    for position, values in enumerate(tuple(batch.translation) + tuple(batch.scale)
                                      + tuple(batch.rotation)):
        values = values if every else values[sure]
        result.low[position] = min(result.low[position], float(values.min()))
        result.high[position] = max(result.high[position], float(values.max()))


def _chunk(result, matrix_type, state, settings, numpy, first, n, data, stride):
    """Take ``n`` elements apart; ``data`` starts at element ``first``'s matrix."""
    if state["layout"] is None:
        state["layout"] = _array_layout(matrix_type, data)
    layout = state["layout"]
    order, depth = settings.order, settings.depth
    span = matrix_type.bytes_needed

    def scalar(position):
        view = memoryview(data)[position * stride:position * stride + span]
        return decompose_data(matrix_type, view, settings, order, layout, depth)

    def scalar_element(position):
        try:
            decomposition = scalar(position)
        except Exception as error:  # a number decompose cannot take: say so, per element
            message = error_text(error)
            result.add(first + position, UNREADABLE, (), None, lambda: marker(message))
            return
        kind, flag_names = kind_and_flags(decomposition)
        parts = None
        if decomposition.is_affine:
            parts = tuple(decomposition.translation or (0.0, 0.0, 0.0)) + \
                tuple(decomposition.scale) + tuple(decomposition.rotation)
        result.add(first + position, kind, flag_names, parts,
                   lambda: summary(decomposition, settings.precision, ascii_output(settings)))

    index_map = canonical_map(matrix_type.count, layout) if numpy is not None else None
    if index_map is None:
        for position in range(n):
            scalar_element(position)
        return
    np = numpy
    raw = _numpy_values(np, data, n, stride, scalar_offsets(matrix_type), matrix_type.scalar)
    canonical = [raw[source] if isinstance(source, int) else source for source in index_map]
    batch = decompose_batch(np, canonical, matrix_type.dtype, order, settings.angles)
    sure = batch.sure
    _count_sure(result, batch, n)
    if result.records is not None:
        _sure_records(np, result, batch, first)
    everything = result.listed in ("all", AFFINE)
    one_by_one = np.ones(n, dtype=bool) if everything else ~sure | (batch.flags != 0)
    flags = batch.flags
    for position in np.nonzero(one_by_one)[0].tolist():  # in index order
        if not sure[position]:
            scalar_element(position)
            continue
        bits = int(flags[position])
        result.add_flags(first + position, flag_names(bits),
                         lambda position=position: summary(scalar(position), settings.precision,
                                                           ascii_output(settings)))


def _sure_records(np, result, batch, first):
    """--json: the records of the elements the vectorised path decided alone."""
    positions = np.nonzero(batch.sure)[0]
    parts = np.concatenate((np.asarray(batch.translation)[:, positions],
                            np.asarray(batch.scale)[:, positions]))
    if result.float32:
        with np.errstate(over="ignore"):
            rounded = parts.astype(np.float32).astype(np.float64)
        parts = np.where(np.isfinite(rounded), rounded, parts)  # beyond float32: unrounded
    result.records.block(np, positions + first, parts, batch.flags[positions])


def _numpy_values(np, data, n, stride, offsets, scalar):
    """(count, n) float64: row k is the k-th stored number of every element."""
    dtype = np.dtype(np.float32 if scalar == "float" else np.float64)
    values = np.empty((len(offsets), n))
    for row, offset in enumerate(offsets):
        values[row] = np.ndarray((n,), dtype, buffer=data, offset=offset, strides=(stride,))
    return values


def _array_layout(matrix_type, data):
    """A plain array's layout: the first element's numbers decide (column-major on a tie)."""
    values = struct.unpack_from(matrix_type.struct_format, data, matrix_type.offset)
    return array_layout(values, "on")


# -- the report ------------------------------------------------------------------------

def report(result: Scan, description: str, expression: str, order: str) -> str:
    """The text ``matrix scan`` prints."""
    lines = ["matrix scan %s: %d elements of %s%s" % (
        expression, result.total, description,
        ", %s" % result.engine if result.engine else "")]
    lines += result.notes
    if result.plain and result.layout is not None:
        lines.append("plain arrays read as %s" % result.layout)
    if result.interrupted:
        lines.append("interrupted: the counts cover elements 0 to %d (%d of %d)" % (
            result.done - 1, result.done, result.total))
    if result.lost:
        lines.append("stopped: %s; the counts cover %s" % (result.lost, covered(result)))
    lines.append("kinds: " + "  ".join("%s %d" % (name, result.kinds[name]) for name in KINDS))
    lines.append("flags: " + "  ".join("%s %d" % (name, result.flags[name]) for name in FLAGS))
    counts = dict(result.kinds, **result.flags)
    for name in ANOMALIES:
        examples = result.examples[name]
        if not examples or result.listed in (name, "all"):
            continue
        lines.append("%s (%d):" % (name, counts[name]))
        lines += ["  [%d] %s" % example for example in examples]
        if counts[name] > len(examples):
            lines.append("  ... %d more: matrix scan %s --list %s" % (
                counts[name] - len(examples), expression, name))
    if result.listed is not None:
        lines.append("--list %s (%d):" % (result.listed, len(result.listing) + result.unlisted))
        lines += ["  [%d] %s" % example for example in sorted(result.listing)]
        if result.unlisted:
            lines.append("  ... %d more not listed (--list shows at most %d)" % (
                result.unlisted, MAX_LISTED))
    if result.low[0] <= result.high[0]:
        digits = result.precision
        lines.append("ranges over %d affine and degenerate elements:" % (
            result.kinds[AFFINE] + result.kinds[DEGENERATE]))
        degree = degree_sign(result.ascii)
        for name, start, unit in (("translation", 0, ""), ("scale", 3, ""),
                                  ("rotation[%s]" % order, 6, degree)):
            lines.append("  %-14s min %s  max %s" % (
                name, triple(result.low[start:start + 3], digits, 0.0, unit),
                triple(result.high[start:start + 3], digits, 0.0, unit)))
    return "\n".join(lines)


# -- matrix scan --json: schema/matrix-scan.schema.json -----------------------------------

SCAN_SCHEMA = "matrix-scan/2"


def json_line(found: Dict[str, Any]) -> str:
    """One JSON Lines line: keys sorted, no NaN (non-finite numbers as "nan", "inf", "-inf")."""
    try:
        return json.dumps(found, sort_keys=True, allow_nan=False)
    except ValueError:
        return json.dumps(json_ready(found), sort_keys=True, allow_nan=False)


def marker_line(expression: str, text: str, kind: str) -> str:
    """The one line of a scan that cannot start."""
    return json_line({"schema": SCAN_SCHEMA, "line": "marker", "expression": expression,
                      "marker": {"kind": kind, "text": text}})


class JsonLines:
    """``matrix scan --json``'s lines, each handed to ``write(line)`` as soon as it is made:
    the header (before the first chunk), one line per chunk (``chunk``, scan's ``on_chunk``),
    the summary (``finish``).  ``notes`` are the adapter's (what the scan reads)."""

    def __init__(self, write: Callable[[str], object], expression: str, description: str,
                 notes: Iterable[str] = ()) -> None:
        self.write, self.expression, self.description = write, expression, description
        self.notes = list(notes)
        self.started = False

    def _start(self, result):
        if not self.started:
            self.started = True
            self.write(json_line({
                "schema": SCAN_SCHEMA, "line": "header", "expression": self.expression,
                "description": self.description, "total": result.total,
                "step": result.records.step if result.records is not None else 1,
                "engine": result.engine, "notes": result.notes + self.notes}))

    def chunk(self, result: Scan, columns: Dict[str, Any]) -> None:
        """One chunk line of ``columns`` (``ChunkRecords.columns``)."""
        self._start(result)
        self.write(json_line(dict(
            columns, schema=SCAN_SCHEMA, line="chunk", done=result.done, total=result.total,
            progress=result.done / result.total if result.total else 1.0)))

    def finish(self, result: Scan, order: str) -> None:
        self._start(result)
        counts = dict(result.kinds, **result.flags)
        ranges = None
        if result.low[0] <= result.high[0]:  # to the digits the text report shows
            ranges = {name: {"min": _rounded(result.low[start:start + 3], result.precision),
                             "max": _rounded(result.high[start:start + 3], result.precision)}
                      for name, start in (("translation", 0), ("scale", 3), ("rotation", 6))}
        self.write(json_line({
            "schema": SCAN_SCHEMA, "line": "summary", "total": result.total,
            "done": result.done, "complete": result.done == result.total,
            "interrupted": result.interrupted, "lost": result.lost, "layout": result.layout,
            "order": order, "kinds": dict(result.kinds), "flags": dict(result.flags),
            "examples": {name: [{"index": index, "summary": text}
                                for index, text in result.examples[name]]
                         for name in ANOMALIES if counts[name]},
            "ranges": ranges}))


def _rounded(values, digits):
    """``values`` to ``digits`` significant digits, -0 as 0."""
    return [float("%.*g" % (digits, value)) + 0.0 for value in values]


def covered(result: Scan) -> str:
    """"elements 0 to 99 (100 of 1000)", or "no element (0 of 1000)"."""
    if not result.done:
        return "no element (0 of %d)" % result.total
    return "elements 0 to %d (%d of %d)" % (result.done - 1, result.done, result.total)


def count_nonfinite(matrix_type: MatrixType, read: Read, address: int, count: int,
                    stride: int) -> int:
    """How many of the matrices hold NaN or infinity (unreadable ones count: they are not
    known to be finite); for breakpoint conditions.  Raises Garbage as ``scan`` does."""
    check_container(address, count, stride)
    numpy, _ = numpy_or_reason()
    span = matrix_type.bytes_needed
    offsets = scalar_offsets(matrix_type)
    per_chunk = Pace(span, stride, READ_PACKETS).elements()
    found, index = 0, 0
    while index < count:
        n = min(per_chunk, count - index)
        data = _read(read, address + index * stride, (n - 1) * stride + span)
        if data is None:
            readable = _readable_prefix(read, address + index * stride, n, stride, span)
            if readable < n:
                found += count_nonfinite(matrix_type, read, address + index * stride,
                                         readable, stride) if readable else 0
                index += readable
                bad = _unreadable_run(read, address, index, count, stride, span)
                found += bad
                index += bad
                continue
            data = _read(read, address + index * stride, (n - 1) * stride + span)
        if numpy is not None:
            values = _numpy_values(numpy, data, n, stride, offsets, matrix_type.scalar)
            found += n - int(numpy.isfinite(values).all(axis=0).sum())
        else:
            view = memoryview(data)
            for position in range(n):
                values = unpack(matrix_type, view[position * stride:position * stride + span])
                total = sum(values)
                if total - total != 0.0:  # NaN, infinity, or a sum that overflowed
                    found += not all(value - value == 0.0 for value in values)
        index += n
    return found


SCAN_USAGE = ("usage: matrix scan EXPR [--field MEMBER] [--count N] [--list KIND] [--limit K] "
              "[--layout L] [--json [--sample N]]")


def parse_scan_command(text: str) -> Tuple[str, Dict[str, Any]]:
    """``EXPR [--field MEMBER] [--count N] [--list KIND] [--limit K] [--layout L] [--json
    [--sample N]]`` -> (expression, {"field", "count", "list", "limit", "layout", "json",
    "sample"}); UsageError with the reason."""
    options = {"field": None, "count": None, "list": None, "limit": 5, "layout": None,
               "json": False, "sample": None}  # type: Dict[str, Any]
    words, expression = text.split(), []
    while words:
        word = words.pop(0)
        if not word.startswith("--"):
            expression.append(word)
            continue
        if word == "--json":
            options["json"] = True
            continue
        name, _, value = word[2:].partition("=")  # type: str, str, Any  # an int once parsed
        if name not in options:
            raise UsageError("unknown option --%s; %s" % (name, SCAN_USAGE))
        value = option_value(name, value, words, SCAN_USAGE)
        if name in ("count", "limit", "sample"):
            try:
                number = int(value, 0)
            except ValueError:
                raise UsageError("--%s needs a number, got %r" % (name, value)) from None
            if number < (1 if name == "sample" else 0):
                raise UsageError("--%s must be >= %d, got %d" % (name, name == "sample", number))
            value = number
        elif name == "list" and value not in LIST_CHOICES:
            raise UsageError("--list takes one of %s, got %r" % (", ".join(LIST_CHOICES), value))
        elif name == "layout":
            try:
                value = normalize_layout(value)
            except ValueError as error:
                raise UsageError(str(error)) from None
        options[name] = value
    if not expression:
        raise UsageError(SCAN_USAGE)
    if options["sample"] is not None and not options["json"]:
        raise UsageError("--sample N goes with --json (the text report counts every element "
                         "anyway); %s" % SCAN_USAGE)
    return " ".join(expression), options


def describe(type_name: str, field: Optional[str], matrix_type: MatrixType) -> str:
    """"Node, field local (glm::mat4: float32, column-major)"."""
    layout = matrix_type.layout or "plain array"
    own = "%s, %s" % (matrix_type.dtype, layout)
    if matrix_type.declared is not None:  # the debug info has the type by name only
        own += ", layout from the catalog"
    if field:
        return "%s, field %s (%s)" % (type_name, field, own)
    return "%s (%s)" % (type_name, own)
