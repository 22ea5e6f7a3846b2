"""Shared by every debugger test: building the C++ fixtures and reading their expectations.

A fixture states its expectations next to the values, as libstdc++'s and
Rust's debugger tests do: ``// expect: NAME => TEXT`` means every debugger,
stopped in ``stop_here()``, shows TEXT as the summary of NAME.
"""

import hashlib
import os
import re
import shutil
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIXTURES = os.path.join(ROOT, "tests", "fixtures")
BUILD = os.path.join(tempfile.gettempdir(), "matrix-printers-fixtures")
# a comment that quotes the syntax (after a '"') is no expectation
_EXPECT = re.compile(r'^[^"]*?//\s*expect:\s*(\w+)\s*=>\s*(.*?)\s*$')


def expectations(source="matrices.cpp"):
    """[(name, summary)] in the order the fixture states them."""
    with open(os.path.join(FIXTURES, source), encoding="utf-8") as handle:
        return [match.groups() for match in map(_EXPECT.search, handle) if match]


def build(source="matrices.cpp", compiler="g++", flags=("-g", "-O0"), output=None,
          libraries=()):
    """Compile tests/fixtures/SOURCE with COMPILER and FLAGS; return the program's path.

    ``libraries`` (e.g. "-lcairo") come after the source.  Builds are cached
    by source path and contents, compiler, flags and libraries.
    """
    path = os.path.join(FIXTURES, source)
    with open(path, "rb") as handle:
        # the path too: debug info names the source file, which DAP breakpoints match
        digest = hashlib.sha1(handle.read() + repr((path, compiler, flags, libraries)).encode()
                              ).hexdigest()[:12]
    os.makedirs(BUILD, exist_ok=True)
    name = os.path.basename(os.path.splitext(source)[0])
    program = output or os.path.join(BUILD, "%s-%s-%s" % (name,
                                                          os.path.basename(compiler), digest))
    if os.path.exists(program) and os.path.getmtime(program) < os.path.getmtime(path):
        # the same source (its hash names the program) in a newer clone: without this, GDB
        # warns "Source file is more recent than executable" into every test's stderr
        os.utime(program)
    if not os.path.exists(program):
        command = [compiler, *flags, "-std=c++17", "-I/usr/include/eigen3", "-o",
                   program + ".tmp", path, *libraries]
        built = subprocess.run(command, capture_output=True, text=True)
        if built.returncode != 0:  # the compiler's own words, not just its exit status
            raise RuntimeError("%s failed:\n%s" % (" ".join(command), built.stderr[-4000:]))
        os.replace(program + ".tmp", program)
    return program


def have(program):
    return shutil.which(program) is not None
