"""README's "Adding a library to the built-in catalog", followed as written.

In a temporary copy of the working tree: the README's three blocks (the table entry, the
fixture, the setup line) are put where each block's first line says, and the GDB and LLDB
library tests run on the new library and pass; without the table entry they fail -- a
forgotten step fails a test.
"""

import os
import re
import subprocess
import sys
import textwrap

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import support  # noqa: E402
from test_new_user import copy_working_tree  # noqa: E402

pytestmark = pytest.mark.slow

SECTION = "### Adding a library to the built-in catalog"
# the first line of each block: "# FILE, NAME" (insert after "NAME = {") or "// FILE" (the file)
_INSERT = re.compile(r"^# (\S+), (\w+)$")
_WHOLE = re.compile(r"^// (tests/fixtures/\S+\.cpp)$")


def _blocks():
    text = open(os.path.join(support.ROOT, "README.md"), encoding="utf-8").read()
    section = text[text.index(SECTION):]
    section = section[:section.index("\n## ")]
    return [textwrap.dedent(block) for block in re.findall(r"```\w*\n(.*?)```", section, re.S)]


def _follow(checkout, blocks):
    """Put each block where its first line says; return the library name the setup adds."""
    name = None
    for block in blocks:
        first, rest = block.split("\n", 1)
        whole, insert = _WHOLE.match(first), _INSERT.match(first)
        if whole:
            with open(os.path.join(checkout, whole.group(1)), "w", encoding="utf-8") as handle:
                handle.write(block)
            continue
        assert insert, "a README block names no place: %r" % first
        path, table = os.path.join(checkout, insert.group(1)), insert.group(2)
        source = open(path, encoding="utf-8").read()
        opening = "\n%s = {\n" % table
        assert opening in source, (insert.group(1), table)
        with open(path, "w", encoding="utf-8") as handle:
            handle.write(source.replace(opening, opening + rest, 1))
        if insert.group(1) == "tests/libraries.py":
            name = re.search(r'"([\w-]+)":', rest).group(1)
    return name


def _library_tests(checkout, name):
    tests = ["tests/gdb/test_gdb_libraries.py", "tests/lldb/test_lldb_libraries.py"]
    return subprocess.run(
        [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-k", name] + tests,
        cwd=checkout, capture_output=True, text=True, timeout=900)


@pytest.fixture(scope="module")
def blocks():
    found = _blocks()
    assert len(found) == 3, "the section should hold the entry, the fixture and the setup"
    return found


def test_the_readme_recipe_adds_a_library_that_both_debuggers_show(blocks, tmp_path):
    if not (support.have("gdb") and support.have("lldb-16")):
        pytest.skip("needs gdb and lldb-16")
    checkout = str(tmp_path / "tree")
    copy_working_tree(checkout)
    name = _follow(checkout, blocks)
    done = _library_tests(checkout, name)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]
    passed = int(re.search(r"(\d+) passed", done.stdout).group(1))
    assert passed >= 4 and "skipped" not in done.stdout.splitlines()[-1], done.stdout[-1500:]


def test_without_the_table_entry_the_library_tests_fail(blocks, tmp_path):
    if not (support.have("gdb") and support.have("lldb-16")):
        pytest.skip("needs gdb and lldb-16")
    checkout = str(tmp_path / "tree")
    copy_working_tree(checkout)
    name = _follow(checkout, [block for block in blocks if "catalog/builtin.py" not in
                              block.split("\n", 1)[0]])
    done = _library_tests(checkout, name)
    assert done.returncode != 0 and "failed" in done.stdout, done.stdout[-1500:]
