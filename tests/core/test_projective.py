"""Issue 2 item 5, projective input.  Expected matrices are written from glm's own formulas
(glm/ext/matrix_clip_space.inl, TEST-VECTORS.md item 11) in builders.py, independently of
matrix_decompose.projection's own frustum_rows."""

import json
import math

import pytest

from builders import affine, column_major, glm_infinite_perspective, glm_perspective, matmul
from matrix_decompose import PROJECTIVE, decompose

FOVY, ASPECT, NEAR, FAR = 60.0, 1.5, 0.1, 100.0


def decoded(rows, depth="gl", **keywords):
    result = decompose(column_major(rows), depth=depth, **keywords)
    assert result.kind == PROJECTIVE
    assert result.translation is None and result.rotation is None and result.scale is None
    return result


def assert_parameters(params, fovy, aspect, near, far, **flags):
    assert abs(params["fovy"] - fovy) < 1e-9
    assert abs(params["aspect"] - aspect) < 1e-12
    assert abs(params["near"] - near) <= 1e-9 * near
    if math.isinf(far):
        assert params["far"] == math.inf and params["infinite_far"] is True
    else:
        assert abs(params["far"] - far) <= 1e-9 * far and params["infinite_far"] is False
    for name, value in flags.items():
        assert params[name] == value, name


@pytest.mark.parametrize("handedness", ["right", "left"])
@pytest.mark.parametrize("depth", ["gl", "d3d"])
def test_perspective_decodes_under_its_depth_range(handedness, depth):
    rows = glm_perspective(FOVY, ASPECT, NEAR, FAR, handedness, depth)
    result = decoded(rows, depth)
    assert_parameters(result.projection, FOVY, ASPECT, NEAR, FAR, handedness=handedness,
                      depth=depth, reversed_z=False)
    assert result.residual < 1e-12
    assert any(("[0, 1]" if depth == "d3d" else "[-1, 1]") in w for w in result.warnings)


def test_perspective_summary_names_the_conventions_assumed():
    # tests/fixtures/matrices.cpp "projection": glm::perspective(radians(60), 1.5, 0.1, 100)
    result = decoded(glm_perspective(FOVY, ASPECT, NEAR, FAR))
    assert result.summary() == ("perspective fovy=60° aspect=1.5 near=0.1 far=100 "
                                "(right-handed, OpenGL depth [-1, 1] assumed)")
    assert result.summary(ascii=True).startswith("perspective fovy=60deg ")
    d3d = decoded(glm_perspective(FOVY, ASPECT, NEAR, FAR, "left", "d3d"), "d3d").summary()
    assert "left-handed" in d3d and "Direct3D/Vulkan depth [0, 1] assumed" in d3d


def test_the_wrong_depth_range_gives_other_planes_but_says_so():
    # one matrix cannot tell gl from d3d: decoded under gl, a ZO matrix reads other planes
    # ZO has A = f/(n-f), B = fn/(n-f); the NO formulas n' = B/(A-1), f' = B/(A+1) then give
    # n' = fn/(2f-n) and f' = f.
    result = decoded(glm_perspective(FOVY, ASPECT, NEAR, FAR, "right", "d3d"), "gl")
    assert_parameters(result.projection, FOVY, ASPECT, FAR * NEAR / (2 * FAR - NEAR), FAR,
                      depth="gl")
    assert "OpenGL depth [-1, 1] assumed" in result.summary()


@pytest.mark.parametrize("handedness", ["right", "left"])
@pytest.mark.parametrize("depth", ["gl", "d3d"])
def test_reversed_z_swaps_near_and_far(handedness, depth):
    rows = glm_perspective(FOVY, ASPECT, FAR, NEAR, handedness, depth)  # "swap n and f"
    result = decoded(rows, depth)
    assert_parameters(result.projection, FOVY, ASPECT, NEAR, FAR, handedness=handedness,
                      reversed_z=True)
    assert "reversed-z" in result.summary()


@pytest.mark.parametrize("handedness", ["right", "left"])
@pytest.mark.parametrize("depth", ["gl", "d3d"])
def test_infinite_far_plane(handedness, depth):
    rows = glm_infinite_perspective(45.0, 16.0 / 9.0, 0.5, handedness, depth)
    result = decoded(rows, depth)
    assert_parameters(result.projection, 45.0, 16.0 / 9.0, 0.5, math.inf,
                      handedness=handedness, reversed_z=False)
    assert "far=inf" in result.summary()
    json.dumps(result.as_dict(), allow_nan=False)


@pytest.mark.parametrize("depth", ["gl", "d3d"])
def test_reversed_z_with_infinite_far(depth):
    # the far -> infinity limit of perspectiveRH with n and f swapped:
    # gl: m22 = (f+n)/(f-n) -> 1, m23 = 2fn/(f-n) -> 2n;  d3d: m22 = n/(f-n) -> 0, m23 = n
    rows = glm_infinite_perspective(45.0, 1.0, 0.5, "right", depth)
    rows[2][2] = 1.0 if depth == "gl" else 0.0
    rows[2][3] = 1.0 if depth == "gl" else 0.5
    result = decoded(rows, depth)
    assert_parameters(result.projection, 45.0, 1.0, 0.5, math.inf, reversed_z=True)


def test_projection_in_as_dict_uses_the_documented_keys():
    params = decoded(glm_perspective(FOVY, ASPECT, NEAR, FAR)).as_dict()["projection"]
    assert {"fovy", "aspect", "near", "far"} <= set(params)
    assert abs(params["fovy"] - FOVY) < 1e-9


def test_glm_issue_1422_perspective_times_translate_is_not_affine():
    # glm issue #1422: perspective(45 deg, 1, 0.1, 100) * translate(0, 0, -5); glm's
    # decompose/recompose loses the w scale.  Its bottom row is (0, 0, -1, 5).
    rows = matmul(glm_perspective(45.0, 1.0, 0.1, 100.0), affine((0.0, 0.0, -5.0)))
    assert rows[3] == [0.0, 0.0, -1.0, 5.0]
    result = decompose(column_major(rows))
    assert result.kind == PROJECTIVE
    assert not result.is_affine
    assert result.rotation is None and result.scale is None
    # P . V with V = translate(0, 0, -5): a camera at (0, 0, 5) looking down -z (issue 8 item 6)
    params = result.projection
    assert params["type"] == "view-projection"
    assert max(abs(a - b) for a, b in zip(params["eye"], (0.0, 0.0, 5.0))) < 1e-12
    assert params["forward"] == (0.0, 0.0, -1.0) and abs(params["fovy"] - 45.0) < 1e-9
    assert result.summary().startswith("view-projection eye=(0, 0, 5) forward=(0, 0, -1) "
                                       "perspective fovy=45° aspect=1 near=0.1 far=100 ")


@pytest.mark.parametrize("bottom", [(0.1, 0.0, 0.0, 1.0), (0.0, 0.0, 1e-6, 1.0)])
def test_other_projective_matrices_get_no_angles(bottom):
    rows = affine((1.0, 2.0, 3.0), None, (2.0, 3.0, 4.0))
    rows[3] = list(bottom)
    result = decompose(column_major(rows))
    assert result.kind == PROJECTIVE
    assert result.rotation is None and result.quaternion is None and result.axis_angle is None
    assert result.projection is None
    assert "R[" not in result.summary() and "projective" in result.summary()
    assert json.loads(json.dumps(result.as_dict()))["rotation"] is None


def test_bottom_row_within_rounding_is_affine():
    rows = affine((1.0, 2.0, 3.0), None, (2.0, 3.0, 4.0))
    rows[3] = [1e-17, 0.0, 0.0, 1.0 + 2e-16]
    assert decompose(column_major(rows)).kind == "affine"


def test_oblique_frustum_is_projective_without_parameters():
    rows = glm_perspective(FOVY, ASPECT, NEAR, FAR)
    rows[2][0] = 0.3  # an oblique near plane (Lengyel's clip-plane trick) is no frustum
    result = decompose(column_major(rows))
    assert result.kind == PROJECTIVE and result.projection is None


@pytest.mark.parametrize("depth", ["gl", "d3d"])
def test_float32_far_plane_prints_only_the_digits_the_data_carries(depth):
    # glm::perspective(60°, 16/9, 0.1, 500) in float32: A + 1 is about -4e-4, so A's float32
    # rounding moves far by about 0.02 — "far=500", not "far=500.017"
    import struct
    flat = column_major(glm_perspective(60.0, 16.0 / 9.0, 0.1, 500.0, "right", depth))
    flat32 = struct.unpack("16f", struct.pack("16f", *flat))
    result = decompose(flat32, dtype="float32", depth=depth)
    assert result.projection["far_digits"] < 6
    assert "near=0.1 far=500 " in result.summary()
    exact = decompose(flat, depth=depth)
    assert exact.projection["far_digits"] >= 10 and "near=0.1 far=500 " in exact.summary()
