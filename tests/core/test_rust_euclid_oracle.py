"""The Rust fixture's expectations (tests/fixtures/rust_euclid) against euclid itself: each
summary, composed back by scipy, must do to a few points what euclid's own transform_point
does to them (``rust_euclid --images``), so an expectation cannot carry a sign or an order
euclid does not have -- its create_rotation turning the other way, its row vectors.

No debugger here: the debugger tests check that the summaries are what GDB and LLDB show."""

import math
import os
import re
import sys

import numpy
import pytest
from scipy.spatial.transform import Rotation

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import rust_fixtures  # noqa: E402

pytestmark = pytest.mark.slow  # builds the crate (cargo) on first use
# float32 numbers, and summaries of six significant digits
TOLERANCE = 1e-4


@pytest.fixture(scope="module")
def euclid():
    return rust_fixtures.expectations(), rust_fixtures.oracle(rust_fixtures.program_or_skip())


def _numbers(summary, name):
    match = re.search(re.escape(name) + r"=\(([^)]*)\)", summary)
    return [float(word.replace("°", "")) for word in match.group(1).split(", ")] if match \
        else None


def _planar_angle(summary):
    return float(re.search(r"R=(-?[\d.]+)°", summary).group(1))


def composed(summary):
    """The map a summary describes, p -> T + R (S p), R as scipy reads R[xyz] (extrinsic x,
    then y, then z); a quaternion's summary is R alone; 2D's R=angle about z."""
    translation, scale = _numbers(summary, "T"), _numbers(summary, "S")
    if "R[xyz]=" in summary:
        rotation = Rotation.from_euler("xyz", _numbers(summary, "R[xyz]"), degrees=True)
        matrix = rotation.as_matrix()
    else:
        angle = math.radians(_planar_angle(summary))
        matrix = numpy.array([[math.cos(angle), -math.sin(angle)],
                              [math.sin(angle), math.cos(angle)]])
    size = len(matrix)
    translation = numpy.array(translation if translation else [0.0] * size)
    scale = numpy.array(scale if scale else [1.0] * size)
    return lambda point: translation + matrix @ (scale * numpy.asarray(point))


def test_every_expectation_has_euclids_images(euclid):
    expected, (images, _) = euclid
    assert sorted(images) == sorted(name for name, _ in expected)


def test_every_summary_maps_points_as_euclid_does(euclid):
    expected, (images, _) = euclid
    for name, summary in expected:
        mapping = composed(summary)
        for point, image in images[name]:
            assert numpy.abs(mapping(point) - numpy.array(image)).max() < TOLERANCE, \
                (name, summary, point, image)


def test_a_quaternions_norm_is_the_one_its_summary_states(euclid):
    expected, (_, norms) = euclid
    assert norms, "no quaternion in the fixture"
    for name, norm in norms.items():
        summary = dict(expected)[name]
        stated = re.search(r" norm=(\S+)$", summary)
        assert abs((float(stated.group(1)) if stated else 1.0) - norm) < TOLERANCE, (name, norm)


def test_the_oracle_can_tell_a_turn_from_its_inverse(euclid):
    """A check that could not fail would prove nothing: the inverse turn of `turned` (what
    its construction's angle alone would say) maps (1, 0, 0) elsewhere."""
    expected, (images, _) = euclid
    inverse = composed(dict(expected)["turned"].replace("-30°", "30°"))
    point, image = images["turned"][1]
    assert numpy.abs(inverse(point) - numpy.array(image)).max() > 0.5
