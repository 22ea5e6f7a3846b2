"""Types no catalog entry names read by their structure (tests/fixtures/structures.cpp) or by
their members, as a transform's parts (tests/fixtures/composites.cpp)."""

import pytest

import lldb_harness
from lldb_harness import support, value_line
from structures_fixture import LOOK_ALIKES


@pytest.fixture(scope="module", params=["clang++", "g++"])
def compiler(request):
    if not support.have(request.param):
        pytest.skip("%s not installed" % request.param)
    return request.param


def _summary(result, name):
    """The text after "NAME = " (a structural type keeps LLDB's children after it: " {")."""
    text = value_line(result.first("frame variable %s" % name)).split(" = ", 1)[1]
    return text[:-2] if text.endswith(" {") else text


def _same_as_bare(program, commands, before=()):
    loaded = lldb_harness.run(program, list(before) + commands)
    bare = lldb_harness.run(program, commands, load=False)
    loaded.assert_clean()
    for command in commands:
        assert loaded.output(command) == bare.output(command), command


@pytest.mark.parametrize("source", sorted(LOOK_ALIKES))
def test_every_structural_type_reads_as_built(compiler, source):
    expected = support.expectations(source)
    result = lldb_harness.run(support.build(source, compiler),
                              ["frame variable %s" % name for name, _ in expected])
    result.assert_clean()
    assert [(name, _summary(result, name)) for name, _ in expected] == expected


@pytest.mark.parametrize("source", sorted(LOOK_ALIKES))
def test_look_alikes_keep_lldbs_own_output(compiler, source):
    _same_as_bare(support.build(source, compiler),
                  ["frame variable %s" % name for name in LOOK_ALIKES[source]])


@pytest.mark.parametrize("source,names", [("structures.cpp", ["ray", "orientation"]),
                                          ("composites.cpp", ["godot", "pose"])])
def test_the_structure_family_switch_turns_the_rule_off(compiler, source, names):
    _same_as_bare(support.build(source, compiler), ["frame variable %s" % name for name in names],
                  before=["matrix disable structure"])


def test_the_report_names_the_rule_that_matched(compiler):
    result = lldb_harness.run(support.build("composites.cpp", compiler), ["matrix godot"])
    result.assert_clean()
    assert "  recognised:  by its structure: composite, members basis (3x3 as rows) + origin " \
        "(translation)" in result.output("matrix godot")


COUNT_CALLS = (
    "script import lldb_formatters.registration as r; calls = {}; original = "
    "r.is_structural_type; r.is_structural_type = lambda t, d=None: (calls.__setitem__("
    "t.GetName(), calls.get(t.GetName(), 0) + 1), original(t, d))[1]")


def test_lldb_asks_the_structural_recognizer_once_per_type():
    """Issue 17.8: the recognizer runs per type, never per value -- LLDB keeps its answer
    (10 000 plain structs printed twice: one call for each of the four types)."""
    program = support.build("bench.cpp")
    run = lldb_harness.run(program, [COUNT_CALLS, "frame variable plain_array",
                                     "frame variable plain_array",
                                     "script print('calls', sorted(calls.items()))"])
    run.assert_clean()
    calls = run.output("script print('calls', sorted(calls.items()))")
    assert calls == ["calls [('Plain', 1), ('Plain[10000]', 1), ('float', 1), ('int', 1)]"], calls
