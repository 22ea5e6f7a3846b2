"""Loading from wherever pip put the packages, without letting that Python shadow LLDB's own."""

import os
import shutil

import lldb_harness

PROVIDERS = os.path.join(lldb_harness.ROOT, "lldb_formatters", "providers.py")
# our directory comes after the one LLDB's own `lldb` module was imported from
SYS_PATH = ("script import os, sys; print('order', sys.path.index(%r) > "
            "sys.path.index(os.path.dirname(os.path.dirname(lldb.__file__))))")


def test_loading_from_another_pythons_site_packages(matrices, tmp_path):
    site = tmp_path / "site-packages"
    for package in ("lldb_formatters", "matrix_decompose", "debugger_common"):
        shutil.copytree(os.path.join(lldb_harness.ROOT, package), str(site / package),
                        ignore=shutil.ignore_patterns("__pycache__"))
    # a package built for another interpreter, which LLDB's Python must not pick up
    (site / "struct.py").write_text("raise ImportError('the wrong struct module')\n")
    command = "command script import " + str(site / "lldb_formatters")
    run = lldb_harness.run(matrices, ["frame variable world", SYS_PATH % str(site),
                                      "script import matrix_decompose, debugger_common; "
                                      "print('core', matrix_decompose.__file__); "
                                      "print('glue', debugger_common.__file__)"],
                           load=False, before=[command])
    run.assert_clean()
    assert run.output("frame variable world") == [
        "(glm::mat4) world = " + dict(lldb_harness.support.expectations())["world"]]
    assert run.output(SYS_PATH % str(site)) == ["order True"]
    assert any(line.startswith("core " + str(site)) for line in run.stdout.splitlines())
    assert any(line.startswith("glue " + str(site)) for line in run.stdout.splitlines())


def test_the_providers_read_bytes_and_never_evaluate():
    with open(PROVIDERS, encoding="utf-8") as handle:
        source = handle.read()
    for call in ("EvaluateExpression", "GetValueForExpressionPath", "CreateValueFromExpression",
                 "GetChildMemberWithName", "HandleCommand"):
        assert call not in source, call
    assert "GetNonSyntheticValue()" in source and "ReadRawData" in source
