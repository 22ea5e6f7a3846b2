"""The README says only true things: its worked example runs as shown, and every
command, setting and function its tables name exists in the debuggers."""

import os
import re
import subprocess
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import support  # noqa: E402

README = os.path.join(support.ROOT, "README.md")
LOAD_GDB = "source %s/gdb_printers/load.py" % support.ROOT
LOAD_LLDB = "command script import %s/lldb_formatters" % support.ROOT


def readme():
    with open(README, encoding="utf-8") as handle:
        return handle.read()


def table_after(heading_cells):
    """Rows (lists of cells, backticks kept) of the first table whose header starts with cells."""
    lines = readme().splitlines()
    for index, line in enumerate(lines):
        cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
        if cells[:len(heading_cells)] == heading_cells:
            rows = []
            for row in lines[index + 2:]:
                if not row.startswith("|"):
                    break
                rows.append([cell.strip() for cell in
                             re.split(r"(?<!\\)\|", row.strip().strip("|"))])
            # a loop over no rows would pass whatever the README says
            assert rows, "the table headed %s in README.md has no rows" % heading_cells
            return rows
    raise AssertionError("no table headed %s in README.md" % heading_cells)


def code(cell):
    match = re.match(r"`([^`]*)`", cell)
    assert match, cell
    return match.group(1).replace("\\|", "|")


def test_worked_example_runs_as_shown():
    text = readme()
    block = text.split("<!-- worked-example -->", 1)[1].split("```", 2)[1]
    commands = []
    for line in block.strip().splitlines():
        if line.startswith("$ "):
            commands.append([line[2:], []])
        elif commands:
            commands[-1][1].append(line)
    assert len(commands) >= 2
    for command, expected in commands:
        done = subprocess.run(command, shell=True, cwd=support.ROOT, capture_output=True,
                              text=True)
        assert done.stdout.splitlines() == expected, command
    # the prose after the block quotes the row-major reading too
    quoted = re.search(r"tool says `([^`]*)`", text).group(1)
    numbers = commands[0][0].split("matrix_decompose", 1)[1]
    done = subprocess.run("python3 -m matrix_decompose --layout row-major " + numbers, shell=True,
                          cwd=support.ROOT, capture_output=True, text=True)
    assert done.stdout.strip() == quoted


def run(base, flag, commands):
    arguments = list(base)
    for command in commands:
        arguments += [flag, command]
    done = subprocess.run(arguments, capture_output=True, text=True, timeout=60)
    return done.stdout + done.stderr


def gdb(*commands):
    return run(["gdb", "-nx", "-batch", "-iex", LOAD_GDB], "-ex", commands)


def lldb(*commands):
    return run(["lldb-16", "--no-lldbinit", "-b", "-o", LOAD_LLDB], "-o", commands)


def test_every_setting_exists_with_its_default():
    rows = table_after(["setting", "values", "default"])
    assert [code(row[0]) for row in rows] == ["order", "angles", "precision", "ascii", "arrays",
                                              "depth", "debug", "children"]
    for name_cell, values, default_cell in rows:
        name, default = code(name_cell), code(default_cell)
        assert "matrix %s is %s." % (name, default) in gdb("show matrix " + name).splitlines()
        if values.startswith("GDB only"):
            continue
        assert "%s = %s" % (name, default) in lldb("matrix show " + name).splitlines()


# placeholders of the command table, filled with harmless values
_FILL = {"NAME": "precision", "VALUE": "6", "REGEX": "^ReadmeCheck$", "[NAME]": "precision",
         "FAMILY": "glm"}


def concrete(command):
    words = [_FILL.get(word, word) for word in re.sub(r"\[--[^]]*\]", "", command).split()]
    return " ".join(words)


def test_every_command_exists():
    rows = table_after(["GDB", "LLDB", "what it does"])
    gdb_help, lldb_help = gdb("help matrix"), lldb("help matrix")
    for gdb_cell, lldb_cell, _ in rows:
        for command, output_of, help_text in ((code(gdb_cell), gdb, gdb_help),
                                              (code(lldb_cell), lldb, lldb_help)):
            if "EXPR" in command:  # needs a program: its syntax is in help matrix
                assert command.replace(" [--", "\n[--").split("\n")[0] in help_text
                assert "[--depth gl|d3d]" in help_text
                continue
            output = output_of(concrete(command))
            assert "error" not in output.lower() and "undefined" not in output.lower(), \
                (command, output)


def test_every_convenience_function_exists():
    rows = table_after(["function", "value"])
    assert len(rows) == 6
    for function_cell, _ in rows:
        name = re.match(r"\$(\w+)\(", code(function_cell)).group(1)
        output = gdb("help function " + name)
        assert "Undefined" not in output and output.strip(), name


def test_every_matrix_printers_command_exists():
    rows = table_after(["command", "what it does"])
    for command_cell, _ in rows:
        words = code(command_cell).split()
        assert words[0] == "matrix-printers"
        done = subprocess.run([sys.executable, "-m", "matrix_install", words[1],
                               "--help"], cwd=support.ROOT, capture_output=True, text=True)
        assert done.returncode == 0, words
        for option in re.findall(r"--[a-z]+", code(command_cell)):
            assert option in done.stdout, (words, option)


@pytest.mark.parametrize("family", ["glm", "eigen", "directx", "unreal", "qt", "arrays", "user"])
def test_every_family_in_the_types_table_is_a_sub_printer(family):
    families = [code(row[0]) for row in table_after(["family", "types", "layout"])]
    assert family in families
    assert "    " + family in gdb("info pretty-printer").splitlines()


LAYERED_PACKAGES = ("matrix_decompose", "debugger_common", "matrix_install")


def _layout_entries():
    """{package: the module file names its README layout entry names}."""
    text = readme()
    section = text[text.index("## Repository layout"):]
    section = section[:section.index("\n## ", 1)] if "\n## " in section[1:] else section
    entries = {}
    for package in LAYERED_PACKAGES:
        start = section.index("- `%s/`" % package)
        end = section.find("\n- `", start + 1)
        entries[package] = set(re.findall(r"`(\w+\.py)`", section[start:end]))
    return entries


def test_the_layout_section_names_every_module_and_only_real_ones():
    entries = _layout_entries()
    assert entries["matrix_decompose"] and entries["debugger_common"]
    for package, named in entries.items():
        modules = set()
        for folder, subfolders, files in os.walk(os.path.join(support.ROOT, package)):
            subfolders[:] = [name for name in subfolders if name != "__pycache__"]
            modules.update(name for name in files
                           if name.endswith(".py") and name not in ("__init__.py", "__main__.py"))
        assert named == modules, (package, sorted(named ^ modules))


def test_every_commands_options_are_those_help_matrix_gives():
    """Issue 22: the table left out `matrix scan --layout`; each command row is its usage line
    in `help matrix` (GDB and LLDB), options and all."""
    rows = table_after(["GDB", "LLDB", "what it does"])
    gdb_help, lldb_help = gdb("help matrix"), lldb("help matrix")
    words = {"gdb": " ".join(gdb_help.split()), "lldb": " ".join(lldb_help.split())}
    for gdb_cell, lldb_cell, _ in rows:
        for command, debugger in ((code(gdb_cell), "gdb"), (code(lldb_cell), "lldb")):
            if command.startswith("matrix ") and "NAME" not in command and \
                    not command.startswith("matrix register"):  # wrapped, its values spelled out
                assert command in words[debugger], (debugger, command)
                # the whole usage: no option of the help's left out at the end
                after = words[debugger].split(command, 1)[1]
                assert not after.startswith(" ["), (debugger, command, after[:40])
    # the register line is wrapped in the help: its options are all there
    register = code(rows[1][0])
    for option in re.findall(r"--[a-z-]+|--MEMBER", register):
        assert option in gdb_help and option in lldb_help, option


def test_scripts_name_only_options_install_deps_takes():
    """Issue 22: build-vscode-extension.sh named an `install-deps.sh --vscode` that is not."""
    scripts = os.path.join(support.ROOT, "scripts")
    with open(os.path.join(scripts, "install-deps.sh"), encoding="utf-8") as handle:
        accepted = set(re.findall(r'"\$\{1:-\}" = "(--[a-z-]+)"', handle.read()))
    assert accepted == {"--test"}
    texts = [readme()] + [open(os.path.join(scripts, name), encoding="utf-8").read()
                          for name in sorted(os.listdir(scripts)) if name.endswith(".sh")]
    for text in texts:
        for option in re.findall(r"install-deps\.sh`? (--[a-z-]+)", text):
            assert option in accepted, option
