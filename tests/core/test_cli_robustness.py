"""Issue 12 item 1 for ``python -m matrix_decompose``: any stdout encoding, any stdin bytes, a
closed pipe, oversized input and extreme numbers give output or one line -- never a traceback."""

import os
import random
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WORLD = ["1", "0", "0", "0", "0", "1", "0", "0", "0", "0", "1", "0", "1", "2", "3", "1"]


def run(args, stdin=b"", encoding="utf-8", stdout=subprocess.PIPE):
    env = dict(os.environ, PYTHONIOENCODING=encoding, LC_ALL="C", LANG="C")
    return subprocess.run([sys.executable, "-m", "matrix_decompose", *args], input=stdin,
                          stdout=stdout, stderr=subprocess.PIPE, cwd=ROOT, env=env, timeout=60)


def test_an_ascii_stdout_gets_deg():
    for option, expected in (([], b"T=(1, 2, 3) R[xyz]=(0deg, 0deg, 0deg) S=(1, 1, 1)\n"),
                             (["--report"], b"  rotation:    xyz (0deg, 0deg, 0deg)\n")):
        done = run(option + WORLD, encoding="ascii:strict")
        assert done.returncode == 0 and done.stderr == b"", done.stderr
        assert expected in done.stdout
    done = run(["--json"] + WORLD, encoding="ascii:strict")
    assert done.returncode == 0 and b'"summary": "T=(1, 2, 3) R[xyz]=(0\\u00b0' in done.stdout


def test_any_bytes_on_a_strict_stdin_are_one_line():
    generator = random.Random(12)
    for _ in range(20):
        data = bytes(generator.randrange(256) for _ in range(generator.randrange(1, 200)))
        done = run([], stdin=data, encoding="utf-8:strict")
        assert done.returncode == 2, (data, done.stderr)
        assert done.stderr.count(b"\n") == 1 and b"Traceback" not in done.stderr


def test_a_closed_pipe_ends_quietly():
    process = subprocess.Popen([sys.executable, "-m", "matrix_decompose", "--report", *WORLD],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
    process.stdout.close()
    status = process.wait(timeout=60)
    errors = process.stderr.read()
    process.stderr.close()
    assert status == 1 and errors == b""


def test_oversized_input_is_refused_before_it_is_all_read():
    done = run([], stdin=b"1 " * (3 << 20))
    assert done.returncode == 2
    assert done.stderr == b"matrix_decompose: input larger than 1048576 bytes: not a matrix\n"


def test_extreme_numbers_never_give_a_traceback():
    huge = ["1.7e308", "1.7e308", "0", "0", "-1.7e308", "1.7e308", "0", "0", "0", "0", "1.7e308",
            "0", "1.7e308", "0", "0", "1"]
    for option in ([], ["--json"], ["--report"]):
        done = run(option + huge)
        assert b"Traceback" not in done.stderr and done.stderr.count(b"\n") <= 1, done.stderr
        assert done.returncode in (0, 1)
        assert (done.returncode == 0) == (done.stderr == b"")
