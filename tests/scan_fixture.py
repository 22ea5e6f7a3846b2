"""What tests/fixtures/scan.cpp plants, and reading `matrix scan` reports, for both debuggers."""

import os
import re

import support

NO_NUMPY = os.path.join(support.ROOT, "tests", "shims", "no-numpy")
# LLDB 16's embedded Python takes its standard library from the first python3 on PATH
# (measured: pyenv's shims first gives pyenv's 3.11.7, without the system's numpy), so
# the debugger runs with PATH as a system without pyenv has it
SYSTEM = {"PATH": os.pathsep.join(part for part in os.environ.get("PATH", "").split(os.pathsep)
                                  if ".pyenv" not in part) or "/usr/bin:/bin"}
WITH_NUMPY = dict(SYSTEM)
HIDDEN = dict(SYSTEM, PYTHONPATH=NO_NUMPY)


def planted(size):
    """{anomaly: [indices]} that scan.cpp builds into `big` of ``size`` elements."""
    return {"non-finite": [17], "degenerate": [123], "projective": [777], "perspective": [777],
            "mirrored": [400, size - 3], "sheared": [401], "non-uniform-scale": [900],
            "unreadable": [], "gimbal-lock": []}


_SECTION = re.compile(r"^((?:--list )?[a-z-]+) \((\d+)\):$")
_EXAMPLE = re.compile(r"^  \[(\d+)\] (.*)$")
_COUNTS = re.compile(r"([a-z-]+) (\d+)")


class Report:
    """A `matrix scan` report: header, counts of kinds and flags, examples by anomaly."""

    def __init__(self, lines):
        start = [i for i, line in enumerate(lines) if line.startswith("matrix scan ")]
        assert start, "no scan report in:\n" + "\n".join(lines)
        lines = lines[start[-1]:]
        self.header = lines[0]
        self.lines = lines
        self.counts, self.examples, section = {}, {}, None
        for line in lines[1:]:
            if line.startswith(("kinds: ", "flags: ")):
                self.counts.update((name, int(n)) for name, n in _COUNTS.findall(line[7:]))
                continue
            match = _SECTION.match(line)
            if match:
                section = self.examples.setdefault(match.group(1), [])
                continue
            match = _EXAMPLE.match(line)
            if match and section is not None:
                section.append((int(match.group(1)), match.group(2)))
            elif not line.startswith("  "):
                section = None
            if line.startswith("ranges over"):
                break

    def indices(self, name):
        return [index for index, _ in self.examples.get(name, [])]


def interrupt_after_progress(arguments, env):
    """Start a debugger, send it SIGINT once a scan prints progress; (stdout, stderr)."""
    import signal
    import subprocess
    import time
    process = subprocess.Popen(arguments, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True, env=env, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        line = ""
        while "matrix scan: " not in line and time.monotonic() < deadline:
            line = process.stderr.readline()
            if not line and process.poll() is not None:
                break
        assert "matrix scan: " in line, "no progress line"
        process.send_signal(signal.SIGINT)
        return process.communicate(timeout=120)
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)


def check_interrupted(report, out, size):
    """The report of an interrupted scan of `big` covers a prefix, and what it found there."""
    done = re.search(r"interrupted: the counts cover elements 0 to (\d+) \((\d+) of %d\)" % size,
                     out)
    assert done, out[-2000:]
    scanned = int(done.group(2))
    assert 0 < scanned < size
    assert sum(report.counts[kind] for kind in ("affine", "degenerate", "projective",
                                                 "non-finite", "unreadable")) == scanned
    assert report.indices("non-finite") == [17]
