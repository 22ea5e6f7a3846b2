import pytest

import lldb_harness

support = lldb_harness.support


def pytest_collection_modifyitems(config, items):
    if lldb_harness.have_lldb():
        return
    skip = pytest.mark.skip(reason=lldb_harness.SKIP_REASON)
    for item in items:
        if "tests/lldb/" in str(item.fspath).replace("\\", "/"):
            item.add_marker(skip)


# the compilers and standard libraries the LLDB tests build matrices.cpp with
BUILDS = {
    "clang++": ("clang++", ("-g", "-O0")),
    "g++": ("g++", ("-g", "-O0")),
    "clang++-libc++": ("clang++", ("-g", "-O0", "-stdlib=libc++")),
}


def build(name, source="matrices.cpp"):
    compiler, flags = BUILDS[name]
    if not support.have(compiler):
        pytest.skip("%s not installed" % compiler)
    # a build that fails is a failure (as on the GDB side), never a skip: the README's test
    # command installs every compiler and library these builds need
    return support.build(source, compiler, flags)


@pytest.fixture(scope="session", params=sorted(BUILDS))
def any_build(request):
    """matrices.cpp from every compiler and standard library."""
    return build(request.param)


@pytest.fixture(scope="session")
def matrices():
    """matrices.cpp from clang++ -g -O0 (libstdc++)."""
    return build("clang++")


@pytest.fixture(scope="session", params=["clang++", "clang++-libc++"])
def scan_program(request):
    """scan.cpp (matrix scan's planted anomalies) with libstdc++ and libc++."""
    return build(request.param, "scan.cpp")


@pytest.fixture(scope="session", params=["clang++", "clang++-libc++"])
def scan_fields(request):
    """scan_fields.cpp (members in anonymous structs and unions) with libstdc++ and libc++."""
    return build(request.param, "scan_fields.cpp")


@pytest.fixture(scope="session")
def scan_libstdcxx():
    return build("clang++", "scan.cpp")
