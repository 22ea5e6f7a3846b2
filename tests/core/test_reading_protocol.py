"""One reading protocol: every kind's reading answers ``summary``, ``report`` and
``children`` itself, and the glue only asks it (no class checks): a new kind is one class."""

import math
import struct

import pytest

from debugger_common import catalog, readout
from debugger_common.settings import Settings

import builders

# w, x, y, z of a turn of 30° about z
_TURN_Z = [math.cos(math.radians(15)), 0.0, 0.0, math.sin(math.radians(15))]


def _bytes(scalar, values):
    return struct.pack("=%d%s" % (len(values), "f" if scalar == "float" else "d"), *values)


# (catalog name, size, numbers in its memory order, a part the children must hold)
CASES = {
    "matrix": ("glm::mat<4, 4, float, (glm::qualifier)0>", 64,
               builders.column_major(builders.affine([1, 2, 3],
                                                     builders.euler_rotation("xyz", [0, 0, 30]),
                                                     [2, 3, 4], [0, 0, 0])),
               ("translation", (1.0, 2.0, 3.0))),
    "quaternion": ("QQuaternion", 16, _TURN_Z, ("norm", (1.0,))),
    # Rotation (x, y, z, w), Translation, Scale3D: four doubles each
    "trs": ("FTransform", 48 * 2, [0, 0, _TURN_Z[3], _TURN_Z[0], 1, 2, 3, 0,
                                   1, 1, 1, 0],
            ("rotation", (0.0, 0.0, 30.0))),
    "2d": ("cairo_matrix_t", 48, [2, 0, 0, 3, 5, 6], ("translation", (5.0, 6.0))),
    "rotator": ("FRotator", 24, [10, 20, 30], ("rotation", (10.0, 20.0, 30.0))),
}


@pytest.mark.parametrize("kind", sorted(CASES))
def test_every_reading_answers_summary_report_and_children_itself(kind):
    name, size, values, part = CASES[kind]
    matrix_type = catalog.classify(name, size)
    assert matrix_type is not None and matrix_type.kind == kind, matrix_type
    if matrix_type.members is not None:  # resolve as an adapter would: members back to back
        matrix_type = catalog.resolve(matrix_type, {
            "Rotation": 0, "Translation": 32, "Scale3D": 64,
            "Pitch": 0, "Yaw": 8, "Roll": 16}.get)
    settings = Settings()
    data = _bytes(matrix_type.scalar, [float(v) for v in values])
    data += bytes(max(0, matrix_type.bytes_needed - len(data)))
    reading = readout.decompose_data(matrix_type, data, settings)
    summary = reading.summary(settings.precision, False)
    assert readout.summary_or_marker(matrix_type, data, settings) == summary
    assert not summary.startswith("<matrix:"), summary
    report = reading.report(settings.precision, False)
    assert summary in report and readout.report_or_marker(matrix_type, data, settings) == report
    children = reading.children()
    assert readout.summary_and_children(matrix_type, data, settings) == (summary, children)
    assert all(isinstance(label, str) and all(isinstance(v, float) for v in numbers)
               for label, numbers in children)
    label, expected = part
    found = dict(children)[label]
    assert found == pytest.approx(expected, abs=1e-6), (label, found)
