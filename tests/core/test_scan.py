"""matrix scan's core: the numpy path against decompose, element by element, and the scan
itself (chunks, unreadable stretches, garbage containers, Ctrl-C) over fake memory.

The property test builds random and adversarial batches (NaN, infinity, zero scale on one to
three axes, mirrors, shear at and around the tolerance, perspective and other projective
matrices, gimbal lock, float32 noise), in every layout and shape the catalog knows and several
Euler orders, and asserts that every element the vectorised path decides alone agrees with
``decompose`` on kind, flags and parts, and that the whole scan -- counts, first indices,
ranges -- is the same with and without numpy.
"""

import math
import os
import struct
import sys
import zlib

import pytest

from matrix_decompose import batch, euler

from debugger_common import catalog, scan
from debugger_common.commands import UsageError
from debugger_common.catalog import MatrixType
from matrix_decompose.decomposition import PRECISIONS, decompose
from debugger_common.settings import Settings

import builders

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import scan_json  # noqa: E402  (tests/scan_json.py)

np = pytest.importorskip("numpy")

ORDERS = ("xyz", "ZYX", "yxz", "XZX", "zxz", "YXY")
TYPES = {
    "glm float": MatrixType("glm", "float", (4, 4), "column-major", 0),
    "eigen rowmajor double": MatrixType("eigen", "double", (4, 4), "row-major", 0),
    "eigen compact": MatrixType("eigen", "float", (3, 4), "column-major", 0),
    "glm mat3": MatrixType("glm", "double", (3, 3), "column-major", 0),
    "user offset": MatrixType("user", "double", (4, 4), "row-major", 8),
    # scalars at byte offsets, not back to back: padded columns or rows
    "bullet transform": catalog.classify("btTransform", 64),
    "glm aligned mat3": catalog.classify("glm::mat<3, 3, float, glm::aligned_highp>", 48),
}


def _affine_rows(rng, adversarial):
    angles = rng.uniform(-180.0, 180.0, 3)
    if adversarial and rng.random() < 0.15:
        angles[1] = rng.choice([90.0, -90.0, 0.0, 180.0])  # poles of both families
    rotation = builders.euler_rotation("xyz", angles.tolist())
    scale = rng.uniform(0.2, 5.0, 3)
    if rng.random() < 0.5:
        scale[:] = scale[0]
    shear = [0.0, 0.0, 0.0]
    if adversarial:
        choice = rng.random()
        if choice < 0.1:
            scale[rng.integers(3)] = 0.0
        elif choice < 0.15:
            scale[:2] = 0.0
        elif choice < 0.2:
            scale[:] = 0.0
        elif choice < 0.3:
            scale[rng.integers(3)] *= -1.0
        elif choice < 0.45:
            # shear at 1/100 to 100 times the float32 tolerance: both sides of every threshold
            shear[rng.integers(3)] = 1e-5 * 10.0 ** rng.uniform(-2.0, 2.0)
        elif choice < 0.5:
            scale[1] = scale[0] * (1.0 + 1e-5 * 10.0 ** rng.uniform(-1.0, 1.0))
        elif choice < 0.55:
            scale[2] = scale[0] * 1e-5 * 10.0 ** rng.uniform(-1.0, 1.0)  # near zero scale
    rows = builders.affine(rng.uniform(-100.0, 100.0, 3).tolist(), rotation, scale.tolist(),
                           shear)
    if adversarial:
        choice = rng.random()
        if choice < 0.05:
            rows[rng.integers(4)][rng.integers(4)] = rng.choice([math.nan, math.inf, -math.inf])
        elif choice < 0.1:
            rows = builders.glm_perspective(rng.uniform(20.0, 100.0), rng.uniform(0.5, 2.0),
                                            0.1, 100.0)
        elif choice < 0.13:
            rows[3][0] = 1e-5 * 10.0 ** rng.uniform(-1.5, 1.5)  # a bottom row near the tolerance
        elif choice < 0.15:
            rows[3] = [0.0, 0.0, 0.0, 0.0]
    return rows


def _stored(rows, matrix_type):
    """The numbers ``matrix_type`` stores for canonical ``rows``, in memory order."""
    flat = [float(v) for v in (builders.column_major(rows) if matrix_type.layout == "column-major"
                               else builders.row_major(rows))]
    if matrix_type.count == 16:
        return flat
    three = [row[:3] for row in rows[:3]] if matrix_type.count == 9 else rows[:3]
    if matrix_type.layout == "column-major":
        return [three[r][c] for c in range(len(three[0])) for r in range(3)]
    return [v for row in three for v in row]


def _batch(seed, matrix_type, size, adversarial):
    rng = np.random.default_rng(seed)
    values = np.array([_stored(_affine_rows(rng, adversarial), matrix_type)
                       for _ in range(size)])
    if matrix_type.scalar == "float":
        values = values.astype(np.float32).astype(np.float64)  # float32 noise, as in memory
    return values


def _memory(values, matrix_type, stride):
    scalar = "f" if matrix_type.scalar == "float" else "d"
    buffer = bytearray(stride * len(values))
    for index, row in enumerate(values.tolist()):
        if matrix_type.elements is None:
            struct.pack_into("=%d%s" % (len(row), scalar), buffer,
                             index * stride + matrix_type.offset, *row)
            continue
        for element, value in zip(matrix_type.elements, row):
            struct.pack_into("=" + scalar, buffer, index * stride + element, value)
    return bytes(buffer)


def _canonical(values, matrix_type):
    index_map = scan.canonical_map(matrix_type.count, matrix_type.layout)
    return [np.ascontiguousarray(values[:, source]) if isinstance(source, int) else source
            for source in index_map]


def _seed(*case):
    """A seed fixed per case (string hashing changes per process), moved by MATRIX_TEST_SEED
    to try other data; every failure names it."""
    base = int(os.environ.get("MATRIX_TEST_SEED", "0"))
    return (zlib.crc32(repr(case).encode()) + base) & 0xFFFFFFFF


def _same_angles(first, second, tolerance):
    return all(abs((a - b + 180.0) % 360.0 - 180.0) <= tolerance for a, b in zip(first, second))


@pytest.mark.parametrize("name", sorted(TYPES))
@pytest.mark.parametrize("order", ORDERS)
@pytest.mark.parametrize("adversarial", [False, True], ids=["random", "adversarial"])
def test_vectorised_elements_agree_with_decompose(name, order, adversarial):
    matrix_type = TYPES[name]
    seed = _seed(name, order, adversarial)
    values = _batch(seed, matrix_type, 300, adversarial)
    _agree_with_decompose(values, matrix_type, order, "seed %d" % seed)
    if not adversarial:  # the fast path is not vacuous: it decides nearly all clean elements
        found = batch.decompose_batch(np, _canonical(values, matrix_type), matrix_type.dtype,
                                      order)
        assert found.sure.mean() > 0.9, "seed %d" % seed


def _agree_with_decompose(values, matrix_type, order, context):
    """Every element the vectorised path decides alone reads as ``decompose`` reads it."""
    found = batch.decompose_batch(np, _canonical(values, matrix_type), matrix_type.dtype, order)
    tolerance = 1e-9 if matrix_type.scalar == "double" else 1e-7
    for index in np.nonzero(found.sure)[0].tolist():
        where = "%s, element %d" % (context, index)
        expected = decompose(values[index].tolist(), matrix_type.layout, order,
                             matrix_type.dtype)
        kind, flags = batch.kind_and_flags(expected)
        got_flags = [flag for flag in batch.FLAGS if found.flags[index] & batch.FLAG_BITS[flag]]
        assert (kind, flags) == ("affine", got_flags), where
        assert np.allclose(found.scale[:, index], expected.scale, rtol=tolerance, atol=0), where
        assert np.allclose(found.translation[:, index], expected.translation, rtol=tolerance,
                           atol=tolerance), where
        assert np.allclose(found.shear[:, index], expected.shear, rtol=1e-6, atol=1e-12), where
        rebuilt = euler.matrix_from_angles([math.radians(a) for a in found.rotation[:, index]],
                                           order)
        # decompose moves an angle within rounding of -180 to 180: that much, no more
        assert np.allclose(rebuilt, expected.rotation_matrix,
                           atol=max(1e-9, 2 * PRECISIONS[matrix_type.dtype].tolerance)), where
        assert _same_angles(found.rotation[:, index], expected.rotation, 1e-6), \
            (where, found.rotation[:, index], expected.rotation)
    return found


@pytest.mark.parametrize("name", ["bullet transform", "glm float", "eigen rowmajor double"])
@pytest.mark.parametrize("order", ORDERS)
def test_half_turns_read_as_decompose_reads_them(name, order):
    """Outer angles at and within rounding of +-180 degrees, and half turns whose sines are
    signed zeros: decompose reads -180 + rounding as 180, and so must the vectorised path
    (seed 204 of bullet/YXY once gave -179.99999848 against 180)."""
    matrix_type = TYPES[name]
    rows = []
    for outer in (180.0, -180.0, -179.9999999, 179.9999999, -179.99999848, -179.999, 0.0, -0.0):
        for middle in (10.192, 45.0, 120.0):
            for angles in ((outer, middle, 30.0), (30.0, middle, outer), (outer, middle, outer)):
                rotation = builders.euler_rotation(order, list(angles))
                rows.append(_stored(builders.affine([1.0, -2.0, 3.0], rotation,
                                                    [0.264, 3.70, 2.45], [0.0, 0.0, 0.0]),
                                    matrix_type))
    values = np.array(rows)
    if matrix_type.scalar == "float":
        values = values.astype(np.float32).astype(np.float64)
    found = _agree_with_decompose(values, matrix_type, order, "half turns")
    assert found.sure.mean() > 0.5  # most of them decided by the fast path, not all deferred


def _read_from(memory, base=0x10000, holes=()):
    def read(address, size):
        start = address - base
        if start < 0 or start + size > len(memory):
            raise ValueError("outside")
        for low, high in holes:
            if start < high and start + size > low:
                raise ValueError("hole")
        return memory[start:start + size]
    return read


def _scan(memory, matrix_type, count, stride, use_numpy, **options):
    return scan.scan(matrix_type, _read_from(memory, **options.pop("memory_options", {})),
                     0x10000, count, stride, Settings(), use_numpy=use_numpy, **options)


def _outcome(result):
    return (result.kinds, result.flags, {name: [index for index, _ in examples]
                                         for name, examples in result.examples.items()},
            result.interrupted, result.done)


@pytest.mark.parametrize("name", sorted(TYPES))
def test_whole_scan_is_the_same_with_and_without_numpy(name, monkeypatch):
    matrix_type = TYPES[name]
    values = _batch(7, matrix_type, 2000, True)
    stride = matrix_type.offset + matrix_type.byte_size + 24  # a struct holding the matrix
    memory = _memory(values, matrix_type, stride)
    monkeypatch.setattr(scan, "CHUNK_ELEMENTS", 300)  # many chunks, one ragged
    fast = _scan(memory, matrix_type, len(values), stride, True, limit=1000)
    slow = _scan(memory, matrix_type, len(values), stride, False, limit=1000)
    assert _outcome(fast) == _outcome(slow)
    assert fast.examples == slow.examples  # the summaries too
    assert np.allclose(fast.low, slow.low, rtol=1e-6, atol=1e-6)
    assert np.allclose(fast.high, slow.high, rtol=1e-6, atol=1e-6)
    assert slow.notes and "pure-Python" in slow.notes[0] and not fast.notes
    expected = {kind: 0 for kind in scan.KINDS}
    for row in values.tolist():
        expected[decompose(row, matrix_type.layout, "xyz", matrix_type.dtype).kind] += 1
    assert fast.kinds == expected


def _planted():
    """A glm::mat4 vector image with anomalies at known indices (built by the builders)."""
    matrix_type = TYPES["glm float"]
    rows = [builders.affine((i, 2.0 * i, -i), builders.euler_rotation("xyz", (i % 90, 10, 20)),
                            (1.0, 1.0, 1.0)) for i in range(1000)]
    rows[17][1][1] = math.nan
    rows[123] = builders.affine((1, 2, 3), None, (2.0, 0.0, 2.0))
    rows[400] = builders.affine((0, 0, 0), None, (1.0, 1.0, -1.0))
    rows[401] = builders.affine((0, 0, 0), None, (1.0, 1.0, 1.0), (0.5, 0.0, 0.0))
    rows[777] = builders.glm_perspective(60.0, 1.5, 0.1, 100.0)
    rows[900] = builders.affine((0, 0, 0), None, (1.0, 2.0, 1.0))
    values = np.array([builders.column_major(r) for r in rows], dtype=np.float64)
    return matrix_type, values.astype(np.float32).astype(np.float64)


@pytest.mark.parametrize("use_numpy", [True, False], ids=["numpy", "pure"])
def test_planted_anomalies_are_found_at_their_indices(use_numpy):
    matrix_type, values = _planted()
    memory = _memory(values, matrix_type, 64)
    result = _scan(memory, matrix_type, 1000, 64, use_numpy)
    found = {name: [index for index, _ in result.examples[name]] for name in scan.ANOMALIES}
    assert found["non-finite"] == [17]
    assert found["degenerate"] == [123]
    assert found["mirrored"] == [400]
    assert found["sheared"] == [401]
    assert found["projective"] == [777] and found["perspective"] == [777]
    assert found["non-uniform-scale"] == [900]
    assert result.kinds["affine"] == 997 and result.done == 1000
    text = scan.report(result, "glm::mat4", "v", "xyz")
    assert "[17] non-finite: nan at [5] (row 1, column 1)" in text
    assert "[777] perspective fovy=60" in text


def test_list_gives_every_element_of_a_kind():
    matrix_type, values = _planted()
    values[500:510, 0] = math.nan
    memory = _memory(values, matrix_type, 64)
    result = _scan(memory, matrix_type, 1000, 64, True, listed="non-finite", limit=2)
    assert [index for index, _ in result.listing] == [17] + list(range(500, 510))
    every = _scan(memory, matrix_type, 1000, 64, True, listed="all")
    assert [index for index, _ in sorted(every.listing)] == list(range(1000))


def test_unreadable_stretches_are_marked_and_the_rest_scanned():
    matrix_type, values = _planted()
    memory = _memory(values, matrix_type, 64)
    # elements 600..649 and the tail from 950 cannot be read
    holes = ((600 * 64 + 10, 650 * 64 - 10), (950 * 64, 1000 * 64))
    for use_numpy in (True, False):
        result = _scan(memory, matrix_type, 1000, 64, use_numpy,
                       memory_options={"holes": holes})
        assert result.kinds["unreadable"] == 100
        assert [index for index, _ in result.examples["unreadable"]] == list(range(600, 605))
        assert result.examples["unreadable"][0][1] == "cannot read 64 bytes at 0x%x" % (
            0x10000 + 600 * 64)
        assert result.examples["non-finite"][0][0] == 17 and result.done == 1000


def test_a_terabyte_of_garbage_takes_few_reads():
    matrix_type = TYPES["glm float"]
    reads = []

    def read(address, size):
        reads.append(address)
        raise ValueError("nothing mapped")
    count = scan.MAX_ELEMENTS  # 256 GiB
    result = scan.scan(matrix_type, read, 0x10000, count, 64, Settings())
    assert result.kinds["unreadable"] == count and len(reads) < 200
    assert len(result.examples["unreadable"]) == 5


@pytest.mark.parametrize("address, count, message", [
    (0x1000, -3, "begin is after end"),
    (0x1000, 10 ** 12, "size 1000000000000 is not plausible"),
    (0, 5, "null data pointer with 5 elements"),
])
def test_garbage_containers_are_refused_in_one_line(address, count, message):
    with pytest.raises(scan.Garbage, match=message):
        scan.scan(TYPES["glm float"], lambda a, s: b"", address, count, 64, Settings())


def test_ctrl_c_keeps_what_was_scanned(monkeypatch):
    matrix_type, values = _planted()
    memory = _memory(values, matrix_type, 64)
    monkeypatch.setattr(scan, "CHUNK_ELEMENTS", 100)
    inner = _read_from(memory)
    calls = []

    def read(address, size):
        calls.append(address)
        if len(calls) == 5:
            raise KeyboardInterrupt
        return inner(address, size)
    result = scan.scan(matrix_type, read, 0x10000, 1000, 64, Settings())
    assert result.interrupted and result.done == 400
    assert sum(result.kinds.values()) == 400 and result.examples["non-finite"][0][0] == 17
    assert "interrupted: the counts cover elements 0 to 399 (400 of 1000)" in \
        scan.report(result, "glm::mat4", "v", "xyz")


def test_progress_is_reported_for_long_scans(monkeypatch):
    matrix_type, values = _planted()
    memory = _memory(values, matrix_type, 64)
    monkeypatch.setattr(scan, "CHUNK_ELEMENTS", 100)
    ticks = iter(range(0, 10 ** 6, 2))
    seen = []
    scan.scan(matrix_type, _read_from(memory), 0x10000, 1000, 64, Settings(),
              progress=lambda done, total: seen.append((done, total)),
              clock=lambda: next(ticks))
    assert seen and all(total == 1000 for _, total in seen)
    assert [done for done, _ in seen] == sorted(done for done, _ in seen)


def _recording(memory, seconds_per_read, clock):
    """(read over ``memory`` that advances ``clock`` by ``seconds_per_read`` a call, the
    sizes it was asked for)."""
    inner, sizes = _read_from(memory), []

    def read(address, size):
        sizes.append(size)
        clock[0] += seconds_per_read
        return inner(address, size)
    return read, sizes


def test_reads_fill_whole_remote_packets():
    """From one packet's worth, doubling up to READ_PACKETS: every read but the last is as
    many whole payloads as it can be, less than one element short."""
    matrix_type, values = _planted()
    memory = _memory(np.tile(values, (80, 1)), matrix_type, 64)
    clock = [0.0]
    read, sizes = _recording(memory, 0.0, clock)
    result = scan.scan(matrix_type, read, 0x10000, 80000, 64, Settings(), clock=lambda: clock[0])
    assert result.done == 80000 and sum(sizes) == 80000 * 64
    packets = [math.ceil(size / scan.READ_PAYLOAD) for size in sizes]
    assert packets[:5] == [1, 2, 4, 8, 8]
    for size, count in zip(sizes[:-1], packets):
        assert count * scan.READ_PAYLOAD - 64 < size <= count * scan.READ_PAYLOAD


def test_a_slow_link_reads_one_packet_at_a_time_and_shows_progress():
    matrix_type, values = _planted()
    memory = _memory(np.tile(values, (20, 1)), matrix_type, 64)
    clock = [0.0]
    read, sizes = _recording(memory, 2 * scan.SLOW_READ, clock)
    seen = []
    scan.scan(matrix_type, read, 0x10000, 20000, 64, Settings(), clock=lambda: clock[0],
              progress=lambda done, total: seen.append(done))
    assert set(sizes[:-1]) == {scan.Pace(64, 64).elements() * 64}
    assert len(seen) >= len(sizes) // 3 - 1  # one a second or so: every third 0.5 s read


def test_canonical_map_follows_the_layouts():
    assert scan.canonical_map(16, "column-major") == list(range(16))
    assert scan.canonical_map(16, "row-major")[:4] == [0, 4, 8, 12]
    assert scan.canonical_map(9, "column-major") == [0, 1, 2, 0.0, 3, 4, 5, 0.0, 6, 7, 8, 0.0,
                                                     0.0, 0.0, 0.0, 1.0]
    assert PRECISIONS["float32"].tolerance > PRECISIONS["float64"].tolerance


def test_scan_arguments():
    assert scan.parse_scan_command("nodes --field local --limit=3 --list mirrored") == (
        "nodes", {"field": "local", "count": None, "list": "mirrored", "limit": 3,
                  "layout": None, "json": False, "sample": None})
    assert scan.parse_scan_command("nodes --json --limit 2")[1]["json"] is True
    assert scan.parse_scan_command("nodes --json --sample 100")[1]["sample"] == 100
    assert scan.parse_scan_command("*p @ 4 --count 0x10")[1]["count"] == 16
    for bad, reason in (("", "usage"), ("v --list wobbly", "--list takes one of"),
                        ("v --count", "needs a value"), ("v --limit -1", ">= 0"),
                        ("v --colour red", "unknown option --colour"),
                        ("v --json --sample 0", ">= 1"), ("v --sample 5", "goes with --json")):
        with pytest.raises(UsageError, match=reason):
            scan.parse_scan_command(bad)


def test_count_nonfinite_with_and_without_numpy(monkeypatch):
    matrix_type, values = _planted()
    values[[3, 999], 15] = math.inf
    memory = _memory(values, matrix_type, 64)
    holes = ((100 * 64, 102 * 64),)
    read = _read_from(memory, holes=holes)
    assert scan.count_nonfinite(matrix_type, read, 0x10000, 1000, 64) == 5
    monkeypatch.setattr(scan, "numpy_or_reason", lambda: (None, "hidden"))
    assert scan.count_nonfinite(matrix_type, read, 0x10000, 1000, 64) == 5
    assert scan.count_nonfinite(matrix_type, read, 0x10000, 10, 64) == 1


@pytest.mark.parametrize("use_numpy", [True, False], ids=["numpy", "pure"])
def test_count_nonfinite_reads_scalars_at_their_offsets(use_numpy, monkeypatch):
    """btTransform's padding holds NaN here; its twelve numbers are finite but the last."""
    matrix_type = TYPES["bullet transform"]
    values = np.array([_stored(builders.affine((1, 2, 3), None, (1.0, 1.0, 1.0)), matrix_type)
                       for _ in range(4)])
    values[2, 11] = math.inf  # the origin's z
    memory = bytearray(_memory(values, matrix_type, 64))
    for index in range(4):
        for pad in (12, 28, 44, 60):
            struct.pack_into("=f", memory, index * 64 + pad, math.nan)
    if not use_numpy:
        monkeypatch.setattr(scan, "numpy_or_reason", lambda: (None, "hidden"))
    assert scan.count_nonfinite(matrix_type, _read_from(bytes(memory)), 0x10000, 4, 64) == 1


def test_ctrl_c_inside_a_chunk_drops_that_whole_chunk(monkeypatch):
    matrix_type, values = _planted()
    memory = _memory(values, matrix_type, 64)
    monkeypatch.setattr(scan, "CHUNK_ELEMENTS", 300)
    real = scan.summary
    calls = []

    def summary(*arguments):  # the examples of the second chunk: interrupted there
        calls.append(1)
        if len(calls) == 4:
            raise KeyboardInterrupt
        return real(*arguments)
    monkeypatch.setattr(scan, "summary", summary)
    for use_numpy in (True, False):
        del calls[:]
        result = _scan(memory, matrix_type, 1000, 64, use_numpy)
        assert result.interrupted and result.done == 300
        assert sum(result.kinds.values()) == 300
        assert [i for i, _ in result.examples["non-finite"]] == [17]
        assert [i for i, _ in result.examples["degenerate"]] == [123]
        assert not result.examples["mirrored"]  # 400 was in the chunk cut short


def test_list_is_bounded_even_for_garbage(monkeypatch):
    monkeypatch.setattr(scan, "MAX_LISTED", 50)

    def read(address, size):
        raise ValueError("nothing mapped")
    result = scan.scan(TYPES["glm float"], read, 0x10000, scan.MAX_ELEMENTS, 64, Settings(),
                       listed="unreadable")
    assert len(result.listing) == 50 and result.unlisted == scan.MAX_ELEMENTS - 50
    text = scan.report(result, "glm::mat4", "v", "xyz")
    assert "--list unreadable (%d):" % scan.MAX_ELEMENTS in text
    assert "  ... %d more not listed (--list shows at most 50)" % (scan.MAX_ELEMENTS - 50) in text
    matrix_type, values = _planted()
    every = _scan(_memory(values, matrix_type, 64), matrix_type, 1000, 64, True, listed="all")
    assert len(every.listing) == 50 and every.unlisted == 950


def test_a_lost_session_stops_the_scan_with_the_debuggers_words(monkeypatch):
    """Reads fail once the connection is gone: the scan stops there (no `unreadable` for the
    rest), keeps the whole chunks it read, and the report says why and how far."""
    matrix_type, values = _planted()
    memory = _memory(values, matrix_type, 64)
    plain = _read_from(memory)
    calls = []

    def read(address, size):
        calls.append(address)
        if address + size > 0x10000 + 550 * 64:  # the connection died in the sixth chunk
            raise OSError("failed to send packet")
        return plain(address, size)
    monkeypatch.setattr(scan, "CHUNK_ELEMENTS", 100)
    gone = scan.watching(read, lambda error: "Remote connection closed (%s)" % error)
    for use_numpy in (True, False):
        result = scan.scan(matrix_type, gone, 0x10000, 1000, 64, Settings(), limit=5,
                           use_numpy=use_numpy)
        assert result.lost == "Remote connection closed (failed to send packet)"
        assert result.kinds["unreadable"] == 0
        assert result.done == sum(result.kinds.values()) == 500
        text = scan.report(result, "glm::mat4", "big", "xyz")
        assert "stopped: Remote connection closed (failed to send packet); the counts cover " \
            "elements 0 to %d (%d of 1000)" % (result.done - 1, result.done) in text
    # a read that fails while the session lives is unreadable memory, as before
    alive = scan.watching(read, lambda error: None)
    result = scan.scan(matrix_type, alive, 0x10000, 1000, 64, Settings(), use_numpy=False)
    assert result.lost is None and result.kinds["unreadable"] == 450


# -- matrix scan --json: JSON Lines ---------------------------------------------------------

SCAN_SCHEMA = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "schema", "matrix-scan.schema.json")


def _json_scan(memory, matrix_type, count, stride, use_numpy, **options):
    """(the Scan, its --json lines parsed)."""
    import json
    lines = []
    writer = scan.JsonLines(lines.append, "v", "glm::mat4 (float32, column-major)", ["reader"])
    result = _scan(memory, matrix_type, count, stride, use_numpy, on_chunk=writer.chunk,
                   **options)
    writer.finish(result, "xyz")
    return result, [json.loads(line) for line in lines], lines


@pytest.mark.parametrize("use_numpy", [True, False], ids=["numpy", "pure"])
def test_json_lines_give_every_element_once_by_chunks(use_numpy, monkeypatch):
    matrix_type, values = _planted()
    memory = _memory(values, matrix_type, 64)
    monkeypatch.setattr(scan, "CHUNK_ELEMENTS", 300)
    holes = ((600 * 64 + 10, 650 * 64 - 10), (950 * 64, 1000 * 64))
    result, parsed, lines = _json_scan(memory, matrix_type, 1000, 64, use_numpy,
                                       memory_options={"holes": holes})
    assert [line["line"] for line in parsed[:1] + parsed[-1:]] == ["header", "summary"]
    chunks = parsed[1:-1]
    assert {line["line"] for line in chunks} == {"chunk"}
    assert all(0 < line["count"] <= 300 and len(line["translations"]) ==
               len(line["scales"]) == 3 * line["count"] for line in chunks)
    elements = scan_json.json_elements(chunks)
    assert [element["index"] for element in elements] == list(range(1000))
    assert [line["progress"] for line in chunks] == sorted(line["progress"] for line in chunks)
    assert chunks[-1]["progress"] == 1.0 and chunks[-1]["done"] == 1000
    kinds = {element["index"]: element["kind"] for element in elements}
    assert kinds[17] == "non-finite" and kinds[123] == "degenerate" and kinds[777] == "projective"
    assert {index for index, kind in kinds.items() if kind == "unreadable"} == \
        set(range(600, 650)) | set(range(950, 1000))
    flags = {element["index"]: element["flags"] for element in elements}
    assert "mirrored" in flags[400] and "sheared" in flags[401] and "perspective" in flags[777]
    assert "non-uniform-scale" in flags[900]
    for element in elements:  # the planted translations, to float32
        i = element["index"]
        if element["kind"] == "affine" and i not in (123, 400, 401, 900):
            assert element["translation"] == pytest.approx([i, 2.0 * i, -i], rel=1e-6, abs=1e-6)
            assert element["scale"] == pytest.approx([1.0, 1.0, 1.0], rel=1e-6)
        if element["kind"] in ("non-finite", "unreadable", "projective"):
            assert element["translation"] is None and element["scale"] is None
    for line in chunks:  # an anomaly's parts are in the flat arrays too
        for anomaly in line["anomalies"]:
            at = 3 * (anomaly["index"] - line["first"])
            assert line["translations"][at:at + 3] == (anomaly["translation"] or [None] * 3)
    summary = parsed[-1]
    assert summary["kinds"] == result.kinds and summary["flags"] == result.flags
    assert summary["complete"] and summary["done"] == 1000 and not summary["interrupted"]
    assert [example["index"] for example in summary["examples"]["non-finite"]] == [17]
    assert all("NaN" not in line and "Infinity" not in line for line in lines)
    jsonschema = pytest.importorskip("jsonschema", reason="jsonschema not installed "
                                     "(scripts/install-deps.sh --test)")
    import json
    with open(SCAN_SCHEMA, encoding="utf-8") as handle:
        schema = json.load(handle)
    for line in parsed:
        jsonschema.validate(line, schema)


def test_json_lines_of_an_interrupted_scan_cover_what_it_counted(monkeypatch):
    matrix_type, values = _planted()
    memory = _memory(values, matrix_type, 64)
    monkeypatch.setattr(scan, "CHUNK_ELEMENTS", 300)
    calls = []
    real = scan.summary

    def summary(*arguments):  # interrupted in the second chunk, as above
        calls.append(1)
        if len(calls) == 4:
            raise KeyboardInterrupt
        return real(*arguments)
    monkeypatch.setattr(scan, "summary", summary)
    result, parsed, _ = _json_scan(memory, matrix_type, 1000, 64, False)
    elements = scan_json.json_elements(parsed)
    assert [element["index"] for element in elements] == list(range(300)) == \
        list(range(result.done))
    assert parsed[-1]["interrupted"] and not parsed[-1]["complete"]


@pytest.mark.parametrize("use_numpy", [True, False], ids=["numpy", "pure"])
def test_a_sampled_scan_gives_every_kth_element_and_every_anomaly(use_numpy, monkeypatch):
    matrix_type, values = _planted()
    memory = _memory(values, matrix_type, 64)
    monkeypatch.setattr(scan, "CHUNK_ELEMENTS", 300)
    result, parsed, _ = _json_scan(memory, matrix_type, 1000, 64, use_numpy, sample=150)
    step = 7  # the smallest k with ceil(1000 / k) <= 150
    assert parsed[0]["step"] == step and {line["step"] for line in parsed[1:-1]} == {step}
    elements = scan_json.json_elements(parsed)
    assert [element["index"] for element in elements] == list(range(1000))
    kept = [e for e in elements if e["kind"] == "affine" and not e["flags"] and
            "sampled out" not in e]
    assert [e["index"] for e in kept] == [i for i in range(0, 1000, step)
                                          if i not in (123, 400, 401, 777, 900)]
    for element in kept:
        i = element["index"]
        assert element["translation"] == pytest.approx([i, 2.0 * i, -i], rel=1e-6, abs=1e-6)
    anomalies = {e["index"]: e for line in parsed[1:-1] for e in line["anomalies"]}
    assert sorted(anomalies) == [17, 123, 400, 401, 777, 900]  # on the grid or not
    assert anomalies[401]["translation"] == [0.0, 0.0, 0.0] and "sheared" in \
        anomalies[401]["flags"]
    assert sum(len(line["translations"]) for line in parsed[1:-1]) == 3 * len(range(0, 1000,
                                                                                 step))
    assert parsed[-1]["kinds"] == result.kinds and result.done == 1000  # every one counted


def test_numpy_and_pure_json_lines_agree(monkeypatch):
    matrix_type, values = _planted()
    memory = _memory(values, matrix_type, 64)
    _, fast, _ = _json_scan(memory, matrix_type, 1000, 64, True)
    _, slow, _ = _json_scan(memory, matrix_type, 1000, 64, False)
    fast_elements = scan_json.json_elements(fast)
    slow_elements = scan_json.json_elements(slow)
    for one, other in zip(fast_elements, slow_elements):
        assert (one["index"], one["kind"], one["flags"]) == \
            (other["index"], other["kind"], other["flags"])
        for part in ("translation", "scale"):
            assert (one[part] is None) == (other[part] is None)
            if one[part] is not None:
                assert one[part] == pytest.approx(other[part], rel=1e-6, abs=1e-6)
    assert len(fast_elements) == len(slow_elements) == 1000
    assert fast[-1]["kinds"] == slow[-1]["kinds"]
