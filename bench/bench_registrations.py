"""Registration cost against the length of a `.matrix-types` file: linear, not quadratic.

    python bench/bench_registrations.py [--lines N] [--lldb]

Loads files of N and 10 N `register` lines (in the core; with --lldb also in a whole
``lldb-16`` process, via $MATRIX_TYPES_FILE) and prints the times and their ratio: about 10 is
linear; quadratic registration (every line compared with every earlier one, or one LLDB regex
formatter per line) shows about 100.
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

from debugger_common import catalog, registrations  # noqa: E402


def registrations_file(directory, lines):
    path = os.path.join(directory, "types%d" % lines)
    with open(path, "w") as handle:
        handle.writelines("register ^Type%d$ --offset 8\n" % index for index in range(lines))
    return path


def core_seconds(path):
    catalog.clear_user_types()
    start = time.perf_counter()
    registrations.load_registrations(path)
    return time.perf_counter() - start


def lldb_seconds(path):
    command = ["lldb-16", "--no-lldbinit", "-b", "-o",
               "command script import " + os.path.join(ROOT, "lldb_formatters")]
    start = time.perf_counter()
    subprocess.run(command, capture_output=True, timeout=900,
                   env=dict(os.environ, MATRIX_TYPES_FILE=path))
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--lines", type=int, default=3000)
    parser.add_argument("--lldb", action="store_true", help="also time whole LLDB processes")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as directory:
        small = registrations_file(directory, args.lines)
        large = registrations_file(directory, 10 * args.lines)
        measures = [("core", core_seconds)] + ([("lldb-16", lldb_seconds)] if args.lldb else [])
        for name, measure in measures:
            first, second = measure(small), measure(large)
            print("%-8s %6d lines %7.2f s   %6d lines %7.2f s   ratio %.1f (10 = linear)"
                  % (name, args.lines, first, 10 * args.lines, second, second / first))


if __name__ == "__main__":
    main()
