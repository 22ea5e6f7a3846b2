"""The README's tables, run (issue 22.2): every command of the commands table with each of its
options, every value of every setting, and the convenience functions' documented errors, in
GDB 13, GDB 18 and LLDB, on a real program (tests/fixtures/scan.cpp).  The commands come from
the tables themselves, so a row added to the README is run the day it is written; a
placeholder this file has no value for fails the test, naming it."""

import os
import re
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [os.path.join(HERE, ".."), os.path.join(HERE, "..", "gdb"),
                os.path.join(HERE, "..", "lldb")]
import gdb_harness  # noqa: E402
import lldb_harness  # noqa: E402
import support  # noqa: E402
from test_readme import code, table_after  # noqa: E402

# what each placeholder of the commands table stands for, on tests/fixtures/scan.cpp
FILL = {"EXPR": "array[3]", "EXPR_A": "array[1]", "EXPR_B": "array[2]", "O": "ZYX",
        "A": "classic", "L": "row-major", "MEMBER": "local", "N": "4", "KIND": "mirrored",
        "K": "2", "REGEX": "^ReadmeCheck$", "BYTES": "64", "FAMILY": "glm",
        "NAME": "precision", "VALUE": "6", "[NAME]": "precision", "FILE": None}
# a scan's EXPR is a container; --field needs struct elements, --layout plain arrays;
# register's K is a kind
COMMAND_FILL = {"scan": {"EXPR": "array", "L": "column-major"}, "register": {"K": "matrix"}}
OPTION_EXPR = {("scan", "--field"): "nodes", ("scan", "--layout"): "raw"}
# register's --MEMBER NAME: a member option of the quaternion kind
REGISTER_MEMBER = "--kind quaternion --x x --y y --z z --w w"
ERROR = re.compile(r"Traceback|Python Exception|Error occurred in Python|\b[Ee]rror:|[Uu]ndefined|"
                   r"unknown option|No symbol|not a valid|invalid|<matrix:")
MARK = "@@ command %d"


def _words(command):
    """(the command without its options, [(option, its value or None)])."""
    # an option that goes with another, [--json [--sample N]]: the pair is an option of its own
    command = re.sub(r"\[(--\S+) \[(--[^\]]*)\]\]", r"[\1] [\1 \2]", command)
    options = re.findall(r"\[(--[^\]]*)\]", command)
    base = re.sub(r"\s*\[--[^\]]*\]", "", command)
    return base, [tuple(option.split(None, 1)) if " " in option else (option, None)
                  for option in options]


def _filled(text, fill):
    found = []
    for word in text.split():
        if word in fill:
            assert fill[word] is not None, word
            found.append(fill[word])
        elif re.fullmatch(r"[A-Z_]+|\[[A-Z_]+\]", word):
            raise AssertionError("the README's placeholder %s has no value in %s" % (
                word, os.path.basename(__file__)))
        else:
            found.append(word)
    return " ".join(found)


def _value(placeholder, fill):
    if "|" in placeholder:
        return placeholder.split("|")[-1]
    return _filled(placeholder, fill)


def invocations(command, matrices_file):
    """Each command line a table row stands for: the command alone, then with each option."""
    base, options = _words(command)
    fill = dict(FILL, FILE=matrices_file)
    verb = base.split()[1] if len(base.split()) > 1 else ""
    fill.update(COMMAND_FILL.get(verb, {}))
    found = [_filled(base, fill)]
    for option, placeholder in options:
        if option == "--MEMBER":
            found.append(_filled(base, fill) + " " + REGISTER_MEMBER)
            continue
        line = _filled(base, dict(fill, EXPR=OPTION_EXPR.get((verb, option), fill["EXPR"])))
        found.append(line + " " + option + ("" if placeholder is None else
                                             " " + _value(placeholder, fill)))
    return found


# GDB writes errors to stderr, which reaches a pipe out of order with stdout: each command
# runs through gdb.execute, its error printed to stdout
_DEFINE = ("python exec('def readme_run(command):\\n try:\\n  gdb.execute(command)\\n"
           " except gdb.error as error:\\n  print(\"error: %s\" % error)')")


def _gdb(gdb, program, commands):
    arguments = [gdb, "-nx", "-batch", "-iex", "set debuginfod enabled off",
                 "-iex", "set width 0", "-iex", "source " + gdb_harness.LOAD, "-iex", _DEFINE,
                 "-ex", "break stop_here", "-ex", "run", "-ex", "up"]
    for index, command in enumerate(commands):
        arguments += ["-ex", "python print(%r)" % (MARK % index),
                      "-ex", "python readme_run(%r)" % command]
    arguments += ["-ex", "python print(%r)" % (MARK % len(commands)), program]
    return _split(_merged(arguments, gdb_harness.environment()), len(commands))


# LLDB's batch mode stops at the first command that fails: each command goes through the
# command interpreter from Python instead, its output and error printed
_HANDLE = ("script result = lldb.SBCommandReturnObject(); "
           "status = lldb.debugger.GetCommandInterpreter().HandleCommand(%r, result); "
           "print((result.GetOutput() or '') + (result.GetError() or ''))")


def _lldb(program, commands):
    arguments = [lldb_harness.LLDB, "--no-lldbinit", "-b", "-o", lldb_harness.IMPORT,
                 "-o", "breakpoint set -n stop_here", "-o", "run", "-o", "up"]
    for index, command in enumerate(commands):
        arguments += ["-o", "script print('%s')" % (MARK % index), "-o", _HANDLE % command]
    arguments += ["-o", "script print('%s')" % (MARK % len(commands)), program]
    return _split(_merged(arguments, lldb_harness.environment()), len(commands))


def _merged(arguments, env):
    done = subprocess.run(arguments, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, env=env, cwd=support.ROOT, timeout=300)
    return done.stdout


def _split(output, count):
    """[the output of command i]: the lines between its mark and the next, without the
    debugger's echo of the commands."""
    lines = output.splitlines()
    marks = [lines.index(MARK % index) if MARK % index in lines else None
             for index in range(count + 1)]
    assert None not in marks, output[-3000:]
    return [[line for line in lines[start + 1:end] if line.strip()
             and not line.startswith("(lldb) ")] for start, end in zip(marks, marks[1:])]


@pytest.fixture(scope="module")
def program():
    return support.build("scan.cpp")


@pytest.fixture(scope="module")
def matrices_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("readme") / "types.matrix"
    path.write_text("matrix register ^ReadmeLoaded$ --scalar double\n", encoding="utf-8")
    return str(path)


def _commands(column):
    return [code(row[column]) for row in table_after(["GDB", "LLDB", "what it does"])]


def _run_commands(run, commands):
    """(command, its output) for each, the output being checked here: not empty where a
    command prints, and no error, traceback or complaint."""
    outputs = run(commands)
    for command, output in zip(commands, outputs):
        text = "\n".join(output)
        assert not ERROR.search(text), (command, text)
    return list(zip(commands, outputs))


def _table_invocations(column, matrices_file):
    found = []
    for command in _commands(column):
        if command.startswith(("help ", "set matrix", "matrix set", "show matrix",
                               "matrix show")):
            found.append(_filled(re.sub(r"\[(NAME)\]", r"NAME", command),
                                 dict(FILL, FILE=matrices_file)))
            continue
        found += invocations(command, matrices_file)
    return found


def _printing(command):
    """Whether a command prints something when it works (enable/disable/set are silent)."""
    return not command.startswith(("matrix enable", "matrix disable", "set matrix",
                                   "matrix set"))


@pytest.mark.parametrize("name", sorted(gdb_harness.GDBS))
def test_every_gdb_command_of_the_table_runs_with_each_option(name, program, matrices_file):
    gdb = gdb_harness.GDBS[name]()
    if not gdb:
        pytest.skip("no %s" % name)
    commands = _table_invocations(0, matrices_file)
    assert len(commands) > 20
    for command, output in _run_commands(lambda lines: _gdb(gdb, program, lines), commands):
        assert output or not _printing(command), command


def test_every_lldb_command_of_the_table_runs_with_each_option(program, matrices_file):
    if not lldb_harness.have_lldb():
        pytest.skip(lldb_harness.SKIP_REASON)
    commands = _table_invocations(1, matrices_file)
    assert len(commands) > 20
    for command, output in _run_commands(lambda lines: _lldb(program, lines), commands):
        assert output or not _printing(command), command


def setting_values(cell):
    """The values a settings-table cell names: outside parentheses, each backticked word
    that a colon, comma, "or", "…", a parenthesis or the cell's end follows; a range
    "1 to 17" as its ends and middle."""
    outside = cell
    while re.search(r"\([^()]*\)", outside):
        outside = re.sub(r"\([^()]*\)", "", outside)
    found = re.findall(r"`([A-Za-z0-9-]+)`(?=\s*(?::|,|\(|or\b|…|$))", outside)
    span = re.search(r"(\d+) to (\d+)", cell)
    if span:
        low, high = int(span.group(1)), int(span.group(2))
        found += [str(low), str((low + high) // 2), str(high)]
    assert found, cell
    return found


def _settings():
    rows = table_after(["setting", "values", "default"])
    return [(code(row[0]), setting_values(row[1]), code(row[2])) for row in rows]


@pytest.mark.parametrize("name", sorted(gdb_harness.GDBS))
def test_every_setting_takes_each_value_the_table_names_in_gdb(name, program):
    gdb = gdb_harness.GDBS[name]()
    if not gdb:
        pytest.skip("no %s" % name)
    commands = []
    for setting, values, default in _settings():
        for value in values + [default]:
            commands += ["set matrix %s %s" % (setting, value), "show matrix " + setting]
        commands.append("set matrix %s readmebogus" % setting)
    outputs = _gdb(gdb, program, commands)
    index = 0
    for setting, values, default in _settings():
        for value in values + [default]:
            assert outputs[index] == [], (setting, value, outputs[index])
            assert outputs[index + 1] == ["matrix %s is %s." % (setting, value)], (
                setting, value, outputs[index + 1])
            index += 2
        assert len(outputs[index]) == 1 and outputs[index][0].startswith("error: "), (
            setting, outputs[index])
        index += 1


def test_every_setting_takes_each_value_the_table_names_in_lldb(program):
    if not lldb_harness.have_lldb():
        pytest.skip(lldb_harness.SKIP_REASON)
    commands = []
    for setting, values, default in _settings():
        for value in values + [default]:
            commands += ["matrix set %s %s" % (setting, value), "matrix show " + setting]
        commands.append("matrix set %s readmebogus" % setting)
    outputs = _lldb(program, commands)
    index = 0
    for setting, values, default in _settings():
        for value in values + [default]:
            assert not ERROR.search("\n".join(outputs[index])), (setting, value, outputs[index])
            assert "%s = %s" % (setting, value) in outputs[index + 1], (
                setting, value, outputs[index + 1])
            index += 2
        assert len(outputs[index]) == 1 and "readmebogus" in outputs[index][0], outputs[index]
        index += 1


def _function_names():
    return [re.match(r"\$(\w+)\(", code(row[0])).group(1)
            for row in table_after(["function", "value"])]


@pytest.mark.parametrize("name", sorted(gdb_harness.GDBS))
def test_the_functions_documented_errors_are_one_line(name, program):
    """README: the index must be 0, 1 or 2 (2.0 is 2; 1.5 is an error); every wrong argument
    is a one-line error; N is needed for a pointer."""
    gdb = gdb_harness.GDBS[name]()
    if not gdb:
        pytest.skip("no %s" % name)
    indexed = [function for function in _function_names()
               if re.search(r"\(M, I\)", function) or function in (
                   "matrix_translation", "matrix_rotation", "matrix_scale")]
    assert indexed == ["matrix_translation", "matrix_rotation", "matrix_scale"]
    commands = []
    for function in indexed:
        commands += ["print $%s(array[3], 2)" % function, "print $%s(array[3], 2.0)" % function,
                     "print $%s(array[3], 1.5)" % function, "print $%s(array[3], 3)" % function,
                     "print $%s(array[3])" % function, "print $%s(held_out, 0)" % function]
    commands += ["print $matrix_count_nonfinite(pointer)", "print $matrix_count_nonfinite(array)",
                 "print $matrix_finite(held_out)", "print $matrix_determinant(array[3], 1)"]
    outputs = _gdb(gdb, program, commands)
    for start in range(0, 6 * len(indexed), 6):
        exact, as_float, fraction, beyond, missing, no_matrix = outputs[start:start + 6]
        assert len(exact) == 1 and exact[0].split(" = ")[1] == as_float[0].split(" = ")[1]
        for wrong in (fraction, beyond, missing, no_matrix):
            assert len(wrong) == 1 and not wrong[0].startswith("$"), (commands[start], wrong)
            assert "Traceback" not in wrong[0]
    pointer, array, finite, extra = outputs[6 * len(indexed):]
    assert len(pointer) == 1 and "pointer" in pointer[0], pointer
    assert len(array) == 1 and re.match(r"\$\d+ = \d+$", array[0]), array
    assert len(finite) == 1 and finite[0].startswith("error: $matrix_finite: "), finite
    assert len(extra) == 1 and not extra[0].startswith("$"), extra
