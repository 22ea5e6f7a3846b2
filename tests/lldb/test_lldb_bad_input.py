"""Bad input gets a one-line marker, never a traceback; core files read like live processes."""

import os
import shutil
import subprocess

import pytest

import lldb_harness
from lldb_harness import support

BAD_INPUT = "lldb_bad_input.cpp"
AT_O0 = lldb_harness.lldb_expectations(BAD_INPUT, "lldb")
AT_O2 = lldb_harness.lldb_expectations(BAD_INPUT, "lldb-O2")


def _build(flags):
    if not support.have("clang++"):
        pytest.skip("clang++ not installed")
    return support.build(BAD_INPUT, "clang++", flags)


def _check(run, expectations):
    run.assert_clean()
    for command, expected in expectations:
        assert run.output(command) == [expected], command


def test_bad_values_show_a_marker():
    assert AT_O0, "the fixture states its expectations"
    _check(lldb_harness.run(_build(("-g", "-O0")), [command for command, _ in AT_O0]), AT_O0)


def test_an_optimized_out_matrix():
    assert AT_O2
    stop = "%s:%d" % (BAD_INPUT, lldb_harness.fixture_line(BAD_INPUT, "// break-O2"))
    run = lldb_harness.run(_build(("-g", "-O2")), [command for command, _ in AT_O2], stop=stop,
                           up=False)
    _check(run, AT_O2)


def test_expanding_an_unreadable_matrix_does_not_raise():
    run = lldb_harness.run(_build(("-g", "-O0")), ["frame variable -P 1 dangling",
                                                   "frame variable -P 1 null_ptr"])
    run.assert_clean()
    # the marker alone, as for a readable matrix through a pointer (issue 22): no raw members
    assert run.output("frame variable -P 1 dangling") == [
        "(glm::mat4 *) dangling = 0x0000000000000010 <matrix: cannot read 64 bytes at 0x10>"]
    assert run.output("frame variable -P 1 null_ptr") == ["(glm::mat4 *) null_ptr = nullptr"]


@pytest.mark.skipif(shutil.which("gdb") is None, reason="gdb writes the core file (gcore)")
def test_a_core_file_shows_the_same_summaries(matrices, tmp_path):
    # LLDB 16 cannot write a Linux core file itself ("no ObjectFile plugins
    # were able to save a core"); GDB's gcore can
    core = str(tmp_path / "matrices.core")
    subprocess.run(["gdb", "-nx", "-batch", "-ex", "break stop_here", "-ex", "run",
                    "-ex", "gcore " + core, matrices], capture_output=True, check=True,
                   timeout=120)
    assert os.path.exists(core)
    expected = dict(support.expectations())
    run = lldb_harness.run(matrices, ["frame variable world eigen_affine d3d",
                                      "frame variable many", "matrix dworld"], core=core)
    run.assert_clean()
    assert run.output("frame variable world eigen_affine d3d") == [
        "(glm::mat4) world = " + expected["world"],
        "(Eigen::Affine3f) eigen_affine = " + expected["eigen_affine"],
        "(D3DMATRIX) d3d = " + expected["d3d"]]
    assert run.output("frame variable many")[1:] == [
        "  [0] = " + expected["world"], "  [1] = " + expected["mirror"], "}"]
    assert "  summary:     " + expected["dworld"] in run.output("matrix dworld")
