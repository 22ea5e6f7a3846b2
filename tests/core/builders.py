"""Independent builders for the core's tests: matrices from known parts.

Pure Python (math only), so the no-numpy smoke module can use them under
the debuggers' /usr/bin/python3 too.  Nothing here calls matrix_decompose:
these are the expectations' side of every comparison.

Conventions (issue 2 item 2): M acts on column vectors, M = T . R . H . S,
rows are M[row][column]; ``column-major`` memory stores M column by column.
"""

import math


def rotation_about(axis, degrees):
    """3x3 rows of the right-handed rotation by ``degrees`` about axis 'x', 'y' or 'z'."""
    cosine, sine = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if axis == "x":
        return [[1.0, 0.0, 0.0], [0.0, cosine, -sine], [0.0, sine, cosine]]
    if axis == "y":
        return [[cosine, 0.0, sine], [0.0, 1.0, 0.0], [-sine, 0.0, cosine]]
    return [[cosine, -sine, 0.0], [sine, cosine, 0.0], [0.0, 0.0, 1.0]]


def matmul(left, right):
    """Product of two square matrices given as rows."""
    size = len(left)
    return [[sum(left[r][k] * right[k][c] for k in range(size)) for c in range(size)]
            for r in range(size)]


def euler_rotation(order, angles):
    """3x3 rows for ``angles`` (degrees) in scipy's notation: lowercase extrinsic, uppercase intrinsic."""
    matrices = [rotation_about(axis, angle) for axis, angle in zip(order.lower(), angles)]
    if order.islower():  # fixed axes: the first rotation is applied first, leftmost last
        return matmul(matrices[2], matmul(matrices[1], matrices[0]))
    return matmul(matrices[0], matmul(matrices[1], matrices[2]))


def identity(size=4):
    return [[1.0 if r == c else 0.0 for c in range(size)] for r in range(size)]


def affine(translation=(0.0, 0.0, 0.0), rotation=None, scale=(1.0, 1.0, 1.0),
           shear=(0.0, 0.0, 0.0)):
    """Canonical 4x4 rows of T . R . H . S; ``rotation`` is 3x3 rows (None: identity);
    ``shear`` is (xy, xz, yz), the upper triangle of the unit upper-triangular H."""
    rotation = rotation or identity(3)
    shear_xy, shear_xz, shear_yz = shear
    upper = [[1.0, shear_xy, shear_xz], [0.0, 1.0, shear_yz], [0.0, 0.0, 1.0]]
    diagonal = [[scale[0], 0.0, 0.0], [0.0, scale[1], 0.0], [0.0, 0.0, scale[2]]]
    linear = matmul(rotation, matmul(upper, diagonal))
    rows = [list(linear[r]) + [float(translation[r])] for r in range(3)]
    return rows + [[0.0, 0.0, 0.0, 1.0]]


def column_major(rows):
    """The 16 (or 9) numbers of ``rows`` stored column by column (glm, OpenGL)."""
    size = len(rows)
    return [rows[r][c] for c in range(size) for r in range(size)]


def row_major(rows):
    """The numbers of ``rows`` stored row by row (Eigen RowMajor, C m[row][col])."""
    return [value for row in rows for value in row]


def rows_from_column_major(flat):
    return [[flat[c * 4 + r] for c in range(4)] for r in range(4)]


def relative_difference(rows, other):
    """Frobenius ||rows - other|| / ||rows||, the measure issue 2 calls the residual."""
    difference = sum((a - b) ** 2 for row, row2 in zip(rows, other) for a, b in zip(row, row2))
    norm = sum(a * a for row in rows for a in row)
    return math.sqrt(difference / norm)


def max_difference(rows, other):
    return max(abs(a - b) for row, row2 in zip(rows, other) for a, b in zip(row, row2))


def angle_difference(first, second):
    """|first - second| in degrees, modulo 360."""
    difference = (first - second) % 360.0
    return min(difference, 360.0 - difference)


def wrapped_angle(angle):
    """``angle`` in degrees moved into (-180, 180]."""
    angle = math.fmod(angle, 360.0)
    if angle <= -180.0:
        angle += 360.0
    elif angle > 180.0:
        angle -= 360.0
    return angle


def twin_triple(order, triple):
    """The other Euler triple of the same rotation, in degrees, from the identities of the two
    solutions: Tait--Bryan (a + 180, 180 - b, c + 180), proper Euler (a + 180, -b, c + 180);
    each angle in (-180, 180]."""
    a, b, c = triple
    proper = order[0].lower() == order[2].lower()
    return tuple(wrapped_angle(angle) for angle in (a + 180.0, -b if proper else 180.0 - b,
                                                    c + 180.0))


def smallest_triples(order, triple, tie=1e-6):
    """The triples a person would write for the rotation of ``triple``: of it and its twin,
    the one with the smaller sum of absolute angles -- both when the sums are within ``tie``
    degrees of each other."""
    given = tuple(wrapped_angle(angle) for angle in triple)
    twin = twin_triple(order, given)
    sums = sum(abs(angle) for angle in given), sum(abs(angle) for angle in twin)
    if abs(sums[0] - sums[1]) <= tie:
        return [given, twin]
    return [given] if sums[0] < sums[1] else [twin]


def float32(value):
    """``value`` rounded to the nearest float32, through struct's 'f' packing."""
    import struct
    return struct.unpack("f", struct.pack("f", value))[0]


# glm/ext/matrix_clip_space.inl, written out (TEST-VECTORS.md item 11) -- not projection.py.
def glm_perspective(fovy_degrees, aspect, near, far, handedness="right", depth="gl"):
    """Canonical rows of glm's perspective{RH,LH}_{NO,ZO}(fovy, aspect, near, far)."""
    focal = 1.0 / math.tan(math.radians(fovy_degrees) / 2.0)
    rows = [[0.0] * 4 for _ in range(4)]
    rows[0][0] = focal / aspect
    rows[1][1] = focal
    if depth == "gl" and handedness == "right":      # perspectiveRH_NO
        rows[2][2] = -(far + near) / (far - near)
        rows[2][3] = -(2.0 * far * near) / (far - near)
        rows[3][2] = -1.0
    elif depth == "gl":                               # perspectiveLH_NO
        rows[2][2] = (far + near) / (far - near)
        rows[2][3] = -(2.0 * far * near) / (far - near)
        rows[3][2] = 1.0
    elif handedness == "right":                       # perspectiveRH_ZO
        rows[2][2] = far / (near - far)
        rows[2][3] = -(far * near) / (far - near)
        rows[3][2] = -1.0
    else:                                             # perspectiveLH_ZO
        rows[2][2] = far / (far - near)
        rows[2][3] = -(far * near) / (far - near)
        rows[3][2] = 1.0
    return rows


def glm_infinite_perspective(fovy_degrees, aspect, near, handedness="right", depth="gl"):
    """glm's infinitePerspective{RH,LH}_{NO,ZO}: the limit far -> infinity."""
    focal = 1.0 / math.tan(math.radians(fovy_degrees) / 2.0)
    sign = -1.0 if handedness == "right" else 1.0
    rows = [[0.0] * 4 for _ in range(4)]
    rows[0][0] = focal / aspect
    rows[1][1] = focal
    rows[2][2] = sign * 1.0
    rows[2][3] = -2.0 * near if depth == "gl" else -near
    rows[3][2] = sign
    return rows
