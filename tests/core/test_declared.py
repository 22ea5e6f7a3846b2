"""Types the debug info has by name only (catalog.declared): which the catalog reads by its
own layout, with which size, and what the summary, report and document say.

The sizes are checked against the compiler's ``sizeof`` with the libraries' real headers
(declared_sizes.cpp, built once; skipped, never passed, where a header is missing)."""

import os
import shutil
import subprocess

import pytest

from debugger_common import catalog, readout, walker
from debugger_common.readout import Unreadable

HERE = os.path.dirname(os.path.abspath(__file__))
QT5 = "/usr/include/x86_64-linux-gnu/qt5"
HEADERS = {"glm/glm.hpp": "libglm-dev", "eigen3/Eigen/Geometry": "libeigen3-dev",
           "osg/Matrixf": "libopenscenegraph-dev", "SFML/Graphics/Transform.hpp": "libsfml-dev",
           "x86_64-linux-gnu/qt5/QtGui/QTransform": "qtbase5-dev"}

# (the type in C++, its name as the debuggers spell it): declared_sizes.cpp prints sizeof of
# each, in this order
SIZED = [
    ("osg::Matrixf", "osg::Matrixf"), ("osg::Matrixd", "osg::Matrixd"), ("osg::Quat", "osg::Quat"),
    ("sf::Transform", "sf::Transform"), ("QTransform", "QTransform"),
    ("QMatrix4x4", "QMatrix4x4"), ("QQuaternion", "QQuaternion"),
    ("QMatrix3x3", "QGenericMatrix<3, 3, float>"),
    ("QGenericMatrix<4, 3, double>", "QGenericMatrix<4, 3, double>"),
    ("glm::mat4", "glm::mat<4, 4, float, (glm::qualifier)0>"),
    ("glm::mat4", "glm::mat<4, 4, float, glm::packed_highp>"),
    ("glm::dmat3", "glm::mat<3, 3, double, glm::packed_highp>"),
    ("glm::mat4x3", "glm::mat<4, 3, float, (glm::qualifier)0>"),
    ("glm::mat3x4", "glm::mat<3, 4, float, glm::packed_highp>"),
    ("Eigen::Matrix4f", "Eigen::Matrix<float, 4, 4, 0, 4, 4>"),
    ("Eigen::Matrix<double, 3, 3, Eigen::RowMajor>", "Eigen::Matrix<double, 3, 3, 1, 3, 3>"),
    ("Eigen::Matrix<float, 3, 4>", "Eigen::Matrix<float, 3, 4, 0, 3, 4>"),
    ("Eigen::Quaternionf", "Eigen::Quaternion<float, 0>"),
    ("Eigen::Quaterniond", "Eigen::Quaternion<double, 0>"),
    ("Eigen::Affine3f", "Eigen::Transform<float, 3, 2, 0>"),
    ("Eigen::Affine2d", "Eigen::Transform<double, 2, 2, 0>"),
    ("Eigen::Transform<double, 3, Eigen::AffineCompact>", "Eigen::Transform<double, 3, 18, 0>"),
]


@pytest.fixture(scope="module")
def sizes(tmp_path_factory):
    """{debugger's name: the compiler's sizeof} from the real headers."""
    absent = sorted({package for header, package in HEADERS.items()
                     if not os.path.exists(os.path.join("/usr/include", header))})
    compiler = shutil.which("g++")
    if absent or compiler is None:
        pytest.skip("g++ or headers missing (apt-get install g++ %s)" % " ".join(absent))
    source = tmp_path_factory.mktemp("declared") / "declared_sizes.cpp"
    source.write_text(
        "#include <cstdio>\n#include <glm/glm.hpp>\n#include <Eigen/Geometry>\n"
        "#include <osg/Matrixf>\n#include <osg/Matrixd>\n#include <osg/Quat>\n"
        "#include <SFML/Graphics/Transform.hpp>\n#include <QtGui/QTransform>\n"
        "#include <QtGui/QMatrix4x4>\n#include <QtGui/QQuaternion>\n#include <QtGui/QMatrix3x3>\n"
        "int main() {\n" + "".join('    std::printf("%%zu\\n", sizeof(%s));\n' % cpp
                                   for cpp, _ in SIZED) + "}\n")
    binary = str(source.with_suffix(""))
    built = subprocess.run([compiler, "-std=c++17", "-I/usr/include/eigen3", "-I" + QT5, "-fPIC",
                            "-DQT_NO_VERSION_TAGGING", "-o", binary, str(source)],
                           capture_output=True, text=True, timeout=300)
    assert built.returncode == 0, built.stderr[-4000:]
    printed = subprocess.run([binary], check=True, capture_output=True, text=True).stdout
    return dict(zip([name for _, name in SIZED], map(int, printed.split())))


@pytest.mark.parametrize("name", [name for _, name in SIZED])
def test_the_catalogs_size_is_the_compilers(sizes, name):
    found = catalog.declared(name)
    assert found is not None and found.declared is not None, found
    assert found.declared.size == sizes[name]
    assert found.bytes_needed <= found.declared.size


def test_a_class_of_a_library_is_trusted_only_with_that_library_loaded():
    osg = catalog.declared("osg::Matrixf").declared
    assert osg.trusted(["/usr/lib/x86_64-linux-gnu/libosg.so.161", "/bin/true"])
    assert osg.trusted(["libosg.so"])
    assert not osg.trusted(["/usr/lib/x86_64-linux-gnu/libosgDB.so.161", "/tmp/program"])
    assert not osg.trusted([])
    assert catalog.declared("QTransform").declared.trusted(["/usr/lib/libQt5Gui.so.5"])
    # Qt 6's QTransform stores m_matrix[3][3] in another order: not Qt 5's layout
    assert not catalog.declared("QTransform").declared.trusted(["/usr/lib/libQt6Gui.so.6"])
    # a header-only template: its name and arguments fix the layout
    assert catalog.declared("Eigen::Matrix<float, 4, 4, 0, 4, 4>").declared.trusted([])


@pytest.mark.parametrize("name", [
    "glm::qua<float, (glm::qualifier)0>",  # x, y, z, w, or w, x, y, z: a macro decides
    "glm::tdualquat<float, (glm::qualifier)0>",
    "glm::mat<3, 3, float, (glm::qualifier)3>",  # aligned: columns padded, or not
    "glm::mat<3, 3, float, glm::aligned_highp>",
    "Eigen::AngleAxis<float>",  # read through its members
    "Eigen::Map<Eigen::Matrix<float, 4, 4, 0, 4, 4>, 0, Eigen::Stride<0, 0> >",
    "Eigen::Matrix<float, -1, -1, 0, -1, -1>",  # its shape is in the value
    "FMatrix",  # its scalar follows its size
    "cv::Mat", "vtkMatrix4x4"])
def test_a_layout_the_catalog_does_not_fix_keeps_the_marker(name):
    assert catalog.declared(name).kind == catalog.INCOMPLETE


def test_names_the_catalog_does_not_know_are_left_alone():
    assert catalog.declared("Matrix") is None  # raylib's name is everyone's
    assert catalog.declared("MyMatrix") is None


def test_a_registration_of_a_catalog_name_keeps_the_marker():
    catalog.register_user_type("^osg::Matrixf$", layout="row-major", overrides=True)
    try:
        assert catalog.declared("osg::Matrixf").kind == catalog.INCOMPLETE
    finally:
        catalog.clear_user_types()


def _glm_pose_bytes():
    import struct
    return struct.pack("=16f", 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1)


def test_the_summary_report_and_document_say_the_layout_is_the_catalogs():
    mat4 = catalog.declared("glm::mat<4, 4, float, glm::packed_highp>")
    data = _glm_pose_bytes()
    assert readout.summary_or_marker(mat4, data) == \
        "T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1) (layout from the catalog)"
    report = readout.report_or_marker(mat4, data).splitlines()
    assert report[-1] == ("  layout:      from the catalog (64 bytes): the debug info has the "
                          "type's name only")
    document = readout.document_or_marker(mat4, data, "*pose", "glm::mat4")
    assert document["summary"].endswith(" (layout from the catalog)")
    assert "layout from the catalog (64 bytes): the debug info has the type's name only" in \
        document["notes"]
    complete = catalog.classify("glm::mat<4, 4, float, glm::packed_highp>", 64)
    assert readout.summary_or_marker(complete, data) == "T=(1, 2, 3) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1)"


class _Type:
    def __init__(self, name, kind, size, target=None):
        self.name, self.kind, self.size, self.target = name, kind, size, target


class _Types:
    """The walker's interface: one pointer at 0x100 to 0x5000, ``loaded`` files."""

    byte_order = "little"

    def __init__(self, loaded):
        self.loaded = loaded

    kind = staticmethod(lambda t: t.kind)
    name = staticmethod(lambda t: t.name)
    size = staticmethod(lambda t: t.size)
    target = staticmethod(lambda t: t.target)
    fields = staticmethod(lambda t: [])

    def read(self, address, size):
        return (0x5000).to_bytes(8, "little")[:size]

    def matrix_type(self, t):
        return catalog.declared(t.name)

    def incomplete_message(self, t):
        return readout.incomplete_message(["Debian clang version 14.0.6"])

    def loaded_files(self):
        return self.loaded


def test_a_scan_of_a_declared_type_steps_by_the_catalogs_size():
    pointer = _Type("osg::Matrixf *", "pointer", 8, _Type("osg::Matrixf", "struct", 0))
    types = _Types(["/usr/lib/x86_64-linux-gnu/libosg.so.161"])
    container = walker.locate(types, pointer, 0x100, count=3)
    assert container.stride == 0  # what the debug info says
    matrix_type, offset, description = walker.element_matrix(types, container, None)
    assert (container.stride, container.count, offset) == (64, 3, 0)
    assert description == "osg::Matrixf (float32, column-major, layout from the catalog)"


def test_a_declared_type_without_its_library_is_the_marker():
    """A program that declares osg::Matrixf but loads no libosg: its class of that name may
    be another, so its size is not taken from the catalog."""
    pointer = _Type("osg::Matrixf *", "pointer", 8, _Type("osg::Matrixf", "struct", 0))
    types = _Types(["/tmp/program", "/lib/x86_64-linux-gnu/libc.so.6"])
    container = walker.locate(types, pointer, 0x100, count=3)
    with pytest.raises(Unreadable) as raised:
        walker.element_matrix(types, container, None)
    assert str(raised.value) == "<matrix: incomplete type: build with -fstandalone-debug>"


def test_a_vector_of_a_declared_type_counts_by_the_catalogs_size():
    container = walker.Container(0x5000, 192, _Type("osg::Matrixf", "struct", 0), 0, None,
                                 byte_span=192)
    walker.element_matrix(_Types(["libosg.so.161"]), container, None)
    assert (container.stride, container.count) == (64, 3)
