"""glm itself as the oracle: tests/core/glm_matrices.cpp compiled once per session.

``glm_matrices(["f translate 1 2 3 rotate 90 0 0 1", ...])`` returns each line's 16 numbers
in memory (column-major) order, exactly as glm computed them in float (``f``), double
(``d``) or float converted to double (``fd``).  Skips when g++ or glm's headers are missing.
"""

import os
import shutil
import subprocess

import pytest

SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "glm_matrices.cpp")


@pytest.fixture(scope="session")
def glm_matrices(tmp_path_factory):
    compiler = shutil.which("g++")
    if compiler is None or not os.path.exists("/usr/include/glm/glm.hpp"):
        pytest.skip("g++ or glm headers missing (apt-get install g++ libglm-dev)")
    binary = str(tmp_path_factory.mktemp("glm") / "glm_matrices")
    subprocess.run([compiler, "-O0", "-std=c++14", "-o", binary, SOURCE], check=True, timeout=300)

    def run(lines):
        done = subprocess.run([binary], input="\n".join(lines) + "\n", capture_output=True,
                              text=True, check=True, timeout=60)
        rows = done.stdout.splitlines()
        assert len(rows) == len(lines) and "error" not in rows, (lines, rows)
        return [[float(word) for word in row.split()] for row in rows]

    return run
