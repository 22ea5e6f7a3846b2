"""The per-library fixtures (tests/fixtures/lib_*.cpp): how to build each, and what it shows.

Each fixture builds its transforms through its library's own functions from
the library's real headers (Debian packages; scripts/install-deps.sh installs
them).  A library whose headers are missing is skipped with the package to
install, never passed.  Every fixture also holds ``inside`` (a struct
``Holder { T value; int id; }`` around its first value), ``through`` (a
pointer to it) and, where the type can live in one, ``listed`` (a
``std::vector`` of two copies): what those show is derived from the first
expectation.
"""

import os

import support

QT = ("-I/usr/include/x86_64-linux-gnu/qt5", "-fPIC")
QT6 = ("-I/usr/include/x86_64-linux-gnu/qt6", "-fPIC")

# name -> (source, extra compiler flags, libraries to link, {header under /usr/include: package})
LIBRARIES = {
    "glm": ("lib_glm.cpp", (), (), {"glm/glm.hpp": "libglm-dev"}),
    "glm-wxyz": ("lib_glm.cpp", ("-DGLM_FORCE_QUAT_DATA_WXYZ",), (), {"glm/glm.hpp": "libglm-dev"}),
    "eigen": ("lib_eigen.cpp", (), (), {"eigen3/Eigen/Geometry": "libeigen3-dev"}),
    "qt": ("lib_qt.cpp", QT, ("-lQt5Gui", "-lQt5Core"),
           {"x86_64-linux-gnu/qt5/QtGui/QTransform": "qtbase5-dev"}),
    # the same fixture against Qt 6, whose QTransform stores its numbers in another order
    "qt6": ("lib_qt.cpp", QT6, ("-lQt6Gui", "-lQt6Core"),
            {"x86_64-linux-gnu/qt6/QtGui/QTransform": "qt6-base-dev"}),
    "assimp": ("lib_assimp.cpp", (), (), {"assimp/types.h": "libassimp-dev"}),
    "bullet": ("lib_bullet.cpp", ("-I/usr/include/bullet",), (),
               {"bullet/LinearMath/btTransform.h": "libbullet-dev"}),
    "bullet-double": ("lib_bullet.cpp", ("-I/usr/include/bullet", "-DBT_USE_DOUBLE_PRECISION"), (),
                      {"bullet/LinearMath/btTransform.h": "libbullet-dev"}),
    "osg": ("lib_osg.cpp", (), ("-losg",), {"osg/Matrixd": "libopenscenegraph-dev"}),
    "ogre": ("lib_ogre.cpp", ("-I/usr/include/OGRE",), ("-lOgreMain",),
             {"OGRE/OgreMatrix4.h": "libogre-1.12-dev"}),
    "irrlicht": ("lib_irrlicht.cpp", (), (), {"irrlicht/matrix4.h": "libirrlicht-dev"}),
    "opencv": ("lib_opencv.cpp", ("-I/usr/include/opencv4",), ("-lopencv_core",),
               {"opencv4/opencv2/core/affine.hpp": "libopencv-core-dev"}),
    "2d": ("lib_2d.cpp", (), ("-lsfml-graphics", "-lcairo", "-lbox2d"),
           {"SFML/Graphics/Transform.hpp": "libsfml-dev", "cairo/cairo.h": "libcairo2-dev",
            "box2d/box2d.h": "libbox2d-dev"}),
    "cglm": ("lib_cglm.cpp", (), (), {"cglm/cglm.h": "libcglm-dev"}),
    "layouts": ("lib_layouts.cpp", (), (), {"glm/glm.hpp": "libglm-dev"}),
    "vtk": ("lib_vtk.cpp", ("-I/usr/include/vtk-9.1",),
            ("-lvtkCommonTransforms-9.1", "-lvtkCommonMath-9.1", "-lvtkCommonCore-9.1"),
            {"vtk-9.1/vtkMatrix4x4.h": "libvtk9-dev"}),
    "kdl": ("lib_kdl.cpp", (), ("-lorocos-kdl",), {"kdl/frames.hpp": "liborocos-kdl-dev"}),
    "tf2": ("lib_tf2.cpp", (), (), {"tf2/LinearMath/Transform.h": "libtf2-dev",
                                    "geometry_msgs/Pose.h": "libgeometry-msgs-dev",
                                    "tf2_geometry_msgs/tf2_geometry_msgs.h":
                                    "libtf2-geometry-msgs-dev"}),
    "ode": ("lib_ode.cpp", (), ("-lode",), {"ode/ode.h": "libode-dev"}),
    "imath": ("lib_imath.cpp", (), (), {"Imath/ImathMatrix.h": "libimath-dev"}),
    "coin": ("lib_coin.cpp", (), ("-lCoin",), {"Inventor/SbMatrix.h": "libcoin-dev"}),
    # test types of raylib's and Apple's documented layouts (no headers on Debian), built by glm
    "raylib": ("lib_raylib.cpp", (), (), {"glm/glm.hpp": "libglm-dev"}),
    "apple": ("lib_apple.cpp", (), (), {"glm/glm.hpp": "libglm-dev"}),
}

# flags one compiler needs for a library: g++ writes the body of a class with a vtable only
# where the vtable is (VTK's are in its library) unless told to write it everywhere
COMPILER_FLAGS = {("vtk", "g++"): ("-femit-class-debug-always",)}


def missing(name):
    """The packages whose headers library ``name`` needs and this machine lacks."""
    headers = LIBRARIES[name][3]
    return sorted({package for header, package in headers.items()
                   if not os.path.exists(os.path.join("/usr/include", header))})


def build(name, compiler, flags=("-g", "-O0")):
    """The compiled fixture of library ``name``."""
    source, extra, libraries, _ = LIBRARIES[name]
    extra = tuple(extra) + COMPILER_FLAGS.get((name, os.path.basename(compiler)), ())
    return support.build(source, compiler, tuple(flags) + extra, libraries=libraries)


def expectations(name):
    return support.expectations(LIBRARIES[name][0])


def has_variable(name, variable):
    with open(os.path.join(support.FIXTURES, LIBRARIES[name][0]), encoding="utf-8") as handle:
        return (" %s = " % variable) in handle.read()


# `matrix register` lines for tests/fixtures/user_kinds.cpp, one per kind the command expresses
USER_KINDS = (
    "matrix register ^PaddedBasis$ --shape 3x3 --stride 16",
    "matrix register ^Orientation$ --kind quaternion --x qx --y qy --z qz --w qw",
    "matrix register ^MyQuat$ --kind quaternion --components wxyz --scalar double",
    "matrix register ^Frame$ --kind basis-origin --basis basis --origin origin --stride 32 "
    "--scalar double",
    "matrix register ^Node$ --kind trs --translation translation --rotation rotation "
    "--scale scale",
    "matrix register ^Affine2$ --kind 2d --scalar double",
    'matrix register "^Grid<3, 3, float>$" --shape 3x3',
)


# declared_types.cpp: library types the program's debug info has by name only (see the file)
DECLARED_SOURCE = "declared_types.cpp"
DECLARED_HEADERS = {"glm/glm.hpp": "libglm-dev", "eigen3/Eigen/Geometry": "libeigen3-dev",
                    "x86_64-linux-gnu/qt5/QtGui/QTransform": "qtbase5-dev"}


def missing_declared():
    """The packages declared_types.cpp needs and this machine lacks."""
    return sorted({package for header, package in DECLARED_HEADERS.items()
                   if not os.path.exists(os.path.join("/usr/include", header))})


def build_declared(compiler="clang++", flags=("-g", "-O0")):
    """declared_types.cpp: its library half compiled without debug info into an object, its
    program half with ``flags`` (clang's default limited debug info) linked with it."""
    library = support.build(DECLARED_SOURCE, compiler, ("-c", "-g0", "-O0", "-DDECLARED_LIBRARY")
                            + QT)
    return support.build(DECLARED_SOURCE, compiler, tuple(flags) + QT,
                         libraries=(library, "-lQt5Gui", "-lQt5Core"))
