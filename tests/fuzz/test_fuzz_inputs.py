"""Random command lines and standard input for ``python -m matrix_decompose``, and random
`.matrix-types` files for the core: one line of output or error, never a traceback, nothing
that takes unbounded time."""

import io
import os
import random
import re
import subprocess
import sys

import pytest

from fuzzing import registration_line, scaled, seed

from matrix_decompose import cli

from debugger_common import catalog, registrations

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WORDS = ["--layout", "row-major", "column-major", "--order", "xyz", "ZYX", "zxz", "bogus",
         "--dtype", "float32", "float64", "--depth", "gl", "d3d", "--precision", "0", "17", "99",
         "--ascii", "--json", "--report", "--", "-", "-1", "-nan(0x400000)", "{", "}", "[", "],",
         "x", "=", "1e308", "-1e308", "1e-320", "nan", "inf", "-inf", "0", "1", "2.5", "$1",
         "glm::mat4", "\u00b0", "\x00", "1,", "{{1,0,0,0},"]


def _argv(generator):
    count = generator.randrange(0, 24)
    words = [generator.choice(WORDS) for _ in range(count)]
    if generator.random() < 0.5:  # often enough numbers to decompose
        words += ["%r" % generator.uniform(-10, 10) for _ in range(generator.choice((9, 12, 16)))]
        generator.shuffle(words)
    return words


def _stdin(generator):
    kind = generator.randrange(3)
    if kind == 0:
        return bytes(generator.randrange(256) for _ in range(generator.randrange(300)))
    if kind == 1:
        return " ".join(generator.choice(WORDS) for _ in range(generator.randrange(40))).encode(
            "utf-8", "surrogatepass")
    return ", ".join("%r" % generator.uniform(-1e3, 1e3) for _ in range(16)).encode()


def _run_in_process(argv, data, monkeypatch):
    stdin = io.TextIOWrapper(io.BytesIO(data), encoding="utf-8", errors="strict")
    stdout = io.TextIOWrapper(io.BytesIO(), encoding="ascii", errors="strict")
    stderr = io.StringIO()
    monkeypatch.setattr(sys, "stdin", stdin)
    monkeypatch.setattr(sys, "stdout", stdout)
    monkeypatch.setattr(sys, "stderr", stderr)
    try:
        status = cli.run(argv)
    except SystemExit as done:  # argparse's --help
        status = done.code
    stdout.flush()
    return status, stdout.buffer.getvalue(), stderr.getvalue()


def test_random_command_lines_and_input_in_process(monkeypatch):
    generator = random.Random(seed())
    for case in range(scaled(3000)):
        argv, data = _argv(generator), _stdin(generator)
        with monkeypatch.context() as patch:
            status, out, err = _run_in_process(argv, data, patch)
        where = "seed %d case %d: %r %r" % (seed(), case, argv, data[:80])
        assert status in (0, 1, 2), where
        assert "Traceback" not in err and err.count("\n") <= 1, (where, err)
        assert (status == 0) == (err == ""), (where, err)


def test_random_command_lines_as_a_process():
    generator = random.Random(seed() + 1)
    for case in range(scaled(30)):
        argv = [word.replace("\x00", "") for word in _argv(generator)]  # no NUL in argv
        data = _stdin(generator)
        encoding = generator.choice(("utf-8", "ascii:strict", "latin-1"))
        done = subprocess.run([sys.executable, "-m", "matrix_decompose", *argv], input=data,
                              capture_output=True, cwd=ROOT, timeout=60,
                              env=dict(os.environ, PYTHONIOENCODING=encoding, LC_ALL="C"))
        where = "seed %d case %d: %r %r %s" % (seed(), case, argv, data[:80], encoding)
        assert done.returncode in (0, 1, 2), where
        assert b"Traceback" not in done.stderr, (where, done.stderr)


NAMES = ["glm::mat<4, 4, float, (glm::qualifier)0>", "Eigen::Transform<double, 3, 2, 0>",
         "MyTransform", "Mat4", "a" * 40 + "<int>", "ns::Matrix<" + "a" * 3000 + ">", ""]


def test_random_registration_files_load_and_patterns_stay_cheap(tmp_path):
    generator = random.Random(seed() + 2)
    path = tmp_path / "types"
    for case in range(scaled(200)):
        catalog.clear_user_types()
        path.write_bytes(b"\n".join(registration_line(generator) for _ in range(30)))
        count, errors = registrations.load_registrations(str(path))
        where = "seed %d case %d" % (seed(), case)
        assert all(error.startswith("%s:" % path) and "\n" not in error for error in errors), \
            (where, errors)
        assert count >= len(catalog.user_types()), where  # a pattern registered twice counts twice
        for user in catalog.user_types():
            assert re.fullmatch(r"\^.*\$", user.pattern, re.DOTALL), (where, user.pattern)
            catalog.check_pattern(user.pattern)  # what was accepted passes the cost check
        for name in NAMES:  # the catalog's verdict on its own types never changes
            found = catalog.classify(name)
            if name.startswith(("glm::", "Eigen::")):
                assert found.family != "user" or any(u.overrides for u in catalog.user_types())
    catalog.clear_user_types()


@pytest.fixture(autouse=True)
def _no_registrations():
    catalog.clear_user_types()
    yield
    catalog.clear_user_types()
