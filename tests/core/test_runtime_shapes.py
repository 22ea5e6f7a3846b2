"""readout.runtime_type: a matrix whose shape, scalar and step live in the value (Eigen's
dynamic matrices and strided Maps, cv::Mat) -> the MatrixType of its numbers, or why not."""

import pytest

from debugger_common import catalog, readout

EIGEN = catalog.classify("Eigen::Matrix<double, -1, -1, 0, -1, -1>", 24)
STRIDED = catalog.classify("Eigen::Map<Eigen::Matrix<float, 4, 4, 0, 4, 4>, 0, "
                           "Eigen::OuterStride<-1> >", 24)
MAT = catalog.classify("cv::Mat", 96)
CV_64F, CV_32F, CV_8U, CV_32FC3 = 0x42FF4006, 0x42FF4005, 0x42FF4000, 0x42FF4015


def mat(rows, cols, flags=CV_64F, step=None, data=0x1000, dims=2):
    size = 8 if flags & 7 == 6 else 4
    return {"data": data, "rows": rows, "cols": cols, "row-major": 1, "dims": dims,
            "flags": flags, "step": cols * size if step is None else step}


def test_an_eigen_dynamic_matrix_is_its_packed_column_major_shape():
    found, address = readout.runtime_type(EIGEN, {"data": 0x2000, "rows": 3, "cols": 4,
                                                  "row-major": 0})
    assert address == 0x2000 and found.shape == (3, 4) and found.layout == "column-major"
    assert found.elements is None and found.scalar == "double" and found.family == "eigen"


def test_a_map_with_an_outer_stride_steps_over_it():
    header = dict(dict(STRIDED.pointer), data=0x2000, **{"outer": 6})
    found, _ = readout.runtime_type(STRIDED, header)
    assert found.elements[:5] == (0, 4, 8, 12, 24)  # column 1 starts 6 floats on


def test_a_cv_mat_reads_its_type_and_its_row_step():
    found, _ = readout.runtime_type(MAT, dict(mat(3, 3, step=32), end=0x1000 + 88))
    assert found.scalar == "double" and found.elements[:4] == (0, 8, 16, 32)
    assert readout.runtime_type(MAT, mat(4, 4, CV_32F))[0].scalar == "float"


@pytest.mark.parametrize("header", [mat(2, 5), mat(4, 4, CV_8U), mat(4, 4, CV_32FC3),
                                    mat(0, 0, data=0), mat(4, 4, dims=3)])
def test_no_transforms_shape_or_type_keeps_the_debuggers_display(header):
    assert readout.runtime_type(MAT, header) == (None, None)


@pytest.mark.parametrize("header,message", [
    (mat(4, 4, data=0), "4x4 matrix whose data pointer is null"),
    (mat(4, 4, step=12), "a step of 12 bytes does not fit 4 doubles"),
    (mat(4, 4, step=36), "a step of 36 bytes does not fit 4 doubles"),
    (dict(mat(4, 4, step=64), end=0x1000 + 128), "a step of 64 bytes takes 4 rows past the "
     "data's end"),
])
def test_a_bad_pointer_or_step_is_a_marker(header, message):
    with pytest.raises(readout.Unreadable) as raised:
        readout.runtime_type(MAT, header)
    assert str(raised.value) == readout.marker(message)


def test_a_value_of_no_transforms_shape_has_no_summary_and_a_marker_report():
    data = readout.runtime_bytes(b"", None)
    assert readout.summary_or_marker(MAT, data) is None
    assert readout.report_or_marker(MAT, data) == readout.marker("no transform's shape")
