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


# `matrix scan` of each container form scan.cpp holds, as both debuggers run it
CONTAINER_SCANS = ("matrix scan nodes --field local", "matrix scan nodes --field world",
                   "matrix scan bones --field world", "matrix scan array",
                   "matrix scan pointer --count 12", "matrix scan doubles", "matrix scan bases",
                   "matrix scan eigen", "matrix scan raw", "matrix scan big --count 100",
                   "matrix scan row_major", "matrix scan compact")


def check_container_scans(reports):
    """What scan.cpp plants in each container, found by the CONTAINER_SCANS (their Reports)."""
    local, world, bones, array, pointer, doubles, bases, eigen, raw, first, rows, compact = \
        reports
    assert local.header.startswith("matrix scan nodes: 50 elements of Node, field local "
                                   "(float32, column-major)")
    assert local.indices("mirrored") == [5] and local.counts["affine"] == 50
    assert world.examples["non-finite"] == [(6, "non-finite: inf at [15] (row 3, column 3)")]
    assert bones.indices("degenerate") == [2] and bones.counts["affine"] == 7  # inherited member
    assert array.indices("degenerate") == [10] and array.counts["affine"] == 63
    assert pointer.header.split(": ")[1].startswith("12 elements of glm::mat")
    assert pointer.indices("degenerate") == [10]
    assert doubles.indices("perspective") == [7] and "float64" in doubles.header
    assert doubles.examples["perspective"][0][1].startswith("perspective fovy=45° aspect=2 "
                                                            "near=0.5 far=50")
    assert bases.examples["mirrored"] == [(4, "R[xyz]=(0°, 0°, 0°) S=(1, 1, -1) mirrored")]
    assert eigen.examples["sheared"] == [
        (3, "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) S=(1, 1, 1) shear=(0.25, 0, 0)")]
    assert raw.indices("non-uniform-scale") == [2] and "plain arrays read as column-major" in \
        raw.lines
    assert first.header.split(": ")[1].startswith("100 elements")
    assert first.indices("non-finite") == [17] and not first.indices("mirrored")
    # Eigen RowMajor (translation stored at 3, 7, 11) and AffineCompact (3x4, 12 numbers)
    assert rows.indices("mirrored") == [4] and "(float32, row-major)" in rows.header
    assert "  translation    min (0, 0, 0)  max (1, 2, 3)" in rows.lines
    assert compact.examples["non-uniform-scale"] == [(1, "T=(0, 0, 0) R[xyz]=(0°, 0°, 0°) "
                                                         "S=(1, 2, 1)")]


# `// scan: COMMAND => LINE` in a fixture: COMMAND prints LINE in every debugger; a line that
# starts with the command's name and a colon is the command's error
_SCAN_EXPECT = re.compile(r"^\s*//\s*scan:\s*(.*?)\s*=>\s*(.*?)\s*$")
_ERROR = re.compile(r"^matrix [a-z]+: ")


def scan_expectations(source):
    """{command: [lines]} of a fixture's ``// scan:`` lines, commands in the fixture's order."""
    found = {}
    with open(os.path.join(support.FIXTURES, source), encoding="utf-8") as handle:
        for match in map(_SCAN_EXPECT.match, handle):
            if match:
                found.setdefault(match.group(1), []).append(match.group(2))
    return found


def check_scan_expectations(expected, output, errors):
    """``output(command)``: the lines COMMAND printed; ``errors``: every error line, without
    the debugger's own prefix.  Each expected line is where it belongs, and an error is the
    command's only output."""
    for command, lines in expected.items():
        # a report's header names the numpy it used, if any; a fixture's line has no indent
        printed = [re.sub(r", numpy \d+(\.\d+)*$", "", line.strip()) for line in output(command)]
        for line in lines:
            if _ERROR.match(line):
                assert line in errors and not printed, (command, line, errors, printed)
            else:
                assert line in printed, (command, line, printed)
