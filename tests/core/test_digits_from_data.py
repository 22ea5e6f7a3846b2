"""Every digit true (issue 18.1): float32 scenes built the way real code builds them (numpy's
float32 arithmetic: T . Rz . Ry . Rx . H . S, each product rounded), each printed; the spread of
each part is measured by moving every stored number by up to two units of float32 rounding and
decomposing again.  No printed angle or shear has a last digit finer than that spread, and
none is further than one unit of its last digit from the parameters the scene was built
from."""

import math
import random
import re

import pytest

from glm_oracle import glm_matrices  # noqa: F401 (fixture)
from matrix_decompose.decomposition import decompose

np = pytest.importorskip("numpy", reason="numpy builds the float32 scenes")

SEED = 1812
SCENES = 150
VARIANTS = 12
NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:e[-+]\d+)?")


def _angle(rng):
    kind = rng.random()
    if kind < 0.3:
        return rng.choice((-1, 1)) * 10 ** rng.uniform(-3, 0)  # tiny
    if kind < 0.4:
        return rng.choice((-1, 1)) * (180 - 10 ** rng.uniform(-2, 0))  # near a half turn
    return rng.uniform(-180, 180)


def _rotation(axis, degrees, dtype=np.float32):
    radians = dtype(math.radians(degrees))
    c, s = np.cos(radians), np.sin(radians)
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m = np.eye(4, dtype=dtype)
    m[i, i], m[i, j], m[j, i], m[j, j] = c, -s, s, c
    return m


def _scene(rng):
    """(float32 4x4 rows, angles, shear) of T . Rz . Ry . Rx . H . S; the middle angle kept
    away from gimbal lock (within 80 degrees), shear small or none."""
    angles = (_angle(rng), rng.uniform(-80, 80) if rng.random() < 0.7 else _angle(rng) / 3,
              _angle(rng))
    shear = (0.0, 0.0, 0.0) if rng.random() < 0.5 else tuple(
        rng.choice((-1, 1)) * 10 ** rng.uniform(-5, -1) for _ in range(3))
    t = np.eye(4, dtype=np.float32)
    t[:3, 3] = [rng.uniform(-100, 100) for _ in range(3)]
    h = np.eye(4, dtype=np.float32)
    h[0, 1], h[0, 2], h[1, 2] = shear
    s = np.diag([np.float32(rng.uniform(0.5, 4)) for _ in range(3)] + [np.float32(1)])
    m = t @ _rotation(2, angles[2]) @ _rotation(1, angles[1]) @ _rotation(0, angles[0]) @ h @ s
    return m.astype(np.float32), angles, shear


def _read(rows):
    return decompose([float(v) for v in rows.T.flatten()], dtype="float32", angles="classic")


def _moved(rows, rng):
    """``rows`` with every number moved by 0, 1 or 2 float32 steps either way."""
    moved = rows.copy()
    for index in np.ndindex(3, 4):
        for _ in range(rng.randrange(3)):
            moved[index] = np.nextafter(moved[index], np.float32(rng.choice((-1, 1)) * np.inf))
    return moved


def _place(text):
    """The place value of the last digit ``text`` prints (1 for "30", 0.01 for "0.01")."""
    mantissa, _, exponent = text.lstrip("-").partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 10.0 ** (int(exponent or 0) - decimals)


def _printed(summary):
    rotation = re.search(r"R\[xyz\]=\(([^)]*)\)", summary).group(1).replace("°", "")
    shear = re.search(r"shear=\(([^)]*)\)", summary)
    return ([part.strip() for part in rotation.split(",")],
            [part.strip() for part in shear.group(1).split(",")] if shear else None)


def _difference(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


def _cases():
    rng = random.Random(SEED)
    return [_scene(rng) for _ in range(SCENES)]


def _glm_cases(glm_matrices):
    """Held-out scenes built by glm itself (float): translate . rotate z . rotate y . rotate x
    . scale, glm's post-multiplying calls, so extrinsic xyz angles (x, y, z)."""
    rng = random.Random(SEED + 2)
    scenes = []
    for _ in range(SCENES):
        angles = (_angle(rng), rng.uniform(-80, 80), _angle(rng))
        scenes.append(("f translate %r %r %r rotate %r 0 0 1 rotate %r 0 1 0 rotate %r 1 0 0 "
                       "scale %r %r %r" % (tuple(rng.uniform(-100, 100) for _ in range(3))
                                           + angles[::-1]
                                           + tuple(rng.uniform(0.5, 4) for _ in range(3))),
                       angles))
    built = glm_matrices([line for line, _ in scenes])
    return [(np.array(flat, dtype=np.float32).reshape(4, 4).T, angles, (0.0, 0.0, 0.0))
            for flat, (_, angles) in zip(built, scenes)]


def test_every_printed_digit_is_above_the_spread_and_true():
    _check_scenes(_cases())


def test_held_out_glm_scenes_print_only_true_digits(glm_matrices):
    _check_scenes(_glm_cases(glm_matrices))


def _check_scenes(scenes):
    rng = random.Random(SEED + 1)
    checked = reduced = 0
    for rows, angles, shear in scenes:
        reading = _read(rows)
        if reading.gimbal_lock or reading.kind != "affine":
            continue
        rotation, printed_shear = _printed(reading.summary())
        variants = [_read(_moved(rows, rng)) for _ in range(VARIANTS)]
        for axis in range(3):
            spread = max(_difference(v.rotation[axis], reading.rotation[axis]) for v in variants)
            text = rotation[axis]
            place = _place(text)
            if abs(float(text)) >= 1e-300:
                significant = len(re.sub(r"[^0-9]", "", text.partition("e")[0]).lstrip("0"))
                reduced += significant < 6
                assert place >= spread or significant == 6, (text, spread, angles)
            # built as angles (classic triple: the same branch away from the pole)
            assert _difference(float(text), angles[axis]) <= place + 2 * spread, (
                text, angles, reading.summary())
            checked += 1
        if printed_shear is not None:
            for axis, text in enumerate(printed_shear):
                spread = max(abs(v.shear[axis] - reading.shear[axis]) for v in variants)
                assert _place(text) >= spread or len(text.lstrip("-0.")) >= 6, (text, spread)
                assert abs(float(text) - shear[axis]) <= _place(text) + 2 * spread, (
                    text, shear, reading.summary())
                checked += 1
    assert checked > 300 and reduced > 20, (checked, reduced)


@pytest.mark.parametrize("degrees, expected", [
    # issue 18: the data fixes the middle angle to about 2e-5 degrees
    (179.99, "R[xyz]=(180°, 0.01°, 180°)"),
    (30.0, "R[xyz]=(0°, 30°, 0°)"),
    (0.5, "R[xyz]=(0°, 0.5°, 0°)"),
])
def test_a_turn_about_y_prints_what_the_data_knows(degrees, expected):
    reading = _read(_rotation(1, degrees))
    assert reading.summary() == "T=(0, 0, 0) %s S=(1, 1, 1)" % expected


def test_a_small_shear_prints_what_the_data_knows():
    h = np.eye(4, dtype=np.float32)
    h[0, 1], h[0, 2], h[1, 2] = np.float32(0.0062), np.float32(-8e-06), np.float32(2.8e-05)
    assert _read(h).summary() == ("T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1) "
                                  "shear=(0.0062, -8e-06, 2.8e-05)")


def test_float64_keeps_its_digits():
    """The same small angle in float64 data is known to 1e-13 degrees: all six digits."""
    rows = _rotation(1, 0.00999439, np.float64)
    reading = decompose([float(v) for v in rows.T.flatten()], dtype="float64")
    assert reading.summary() == "T=(0, 0, 0) R[xyz]=(0°, 0.00999439°, 0°) S=(1, 1, 1)"
    assert _read(rows.astype(np.float32)).summary() == \
        "T=(0, 0, 0) R[xyz]=(0°, 0.01°, 0°) S=(1, 1, 1)"
