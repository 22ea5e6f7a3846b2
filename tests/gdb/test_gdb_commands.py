"""Issue 22: the `matrix` commands where the README and the behaviour disagreed, in both GDBs."""

from gdb_harness import NO_TRACEBACK, STOP, printed, run, support

WORLD = dict(support.expectations("matrices.cpp"))["world"]
MISSING_MEMBER = "matrix register ^Plain$ --kind quaternion --x nope --y b --z b --w b"
CATALOG_NOTE = ("matrix: glm::mat4 (glm::mat<4, 4, float, (glm::qualifier)0>) is a catalog type "
                "(glm), which keeps its reading; add --override-catalog to read it as registered")


def test_a_registered_member_that_does_not_exist_is_named(gdb, matrices):
    # registered before the program is loaded: said when a value is shown or `matrix`-ed
    lines, errors = run(gdb, matrices, STOP + ["print plain", "matrix plain"],
                        before=[MISSING_MEMBER])
    assert "$1 = <matrix: Plain has no member nope>" in lines
    assert "<matrix: Plain has no member nope>" in lines
    # registered where GDB knows the type: refused at once, and gone
    shown, refused, _ = printed(gdb, matrices, ["plain"], prelude=[MISSING_MEMBER])
    assert "Plain has no member nope" in refused.splitlines()
    assert shown[0].startswith("{a = ")  # GDB's own output: no registration is left
    assert not NO_TRACEBACK.search(errors + refused)


def test_a_registration_a_catalog_type_ignores_says_so(gdb, matrices):
    lines, errors = run(gdb, matrices, STOP + [
        "matrix register ^glm::mat4$", "print world", "matrix register ^D3DXMATRIX$",
        "matrix register ^glm::mat4$ --override-catalog"])
    assert CATALOG_NOTE in lines
    assert "$1 = " + WORLD in lines
    assert any(line.startswith("matrix: D3DXMATRIX is a catalog type (directx), which keeps "
                               "its reading") for line in lines)
    assert sum(line.startswith("matrix: ") for line in lines) == 2  # none for the override
    assert not NO_TRACEBACK.search(errors)


def test_an_unknown_option_of_matrix_is_an_error_naming_it(gdb, matrices):
    _, errors = run(gdb, matrices, STOP + ["matrix world --bogus", "matrix world --order"])
    usage = "usage: matrix EXPR [--order O] [--angles A] [--layout L] [--depth gl|d3d] [--json]"
    assert "unknown option --bogus; " + usage in errors.splitlines()
    assert "option --order needs a value; " + usage in errors.splitlines()
    assert "syntax error" not in errors


def test_matrix_disable_and_enable_one_family(gdb, matrices):
    lines, errors = run(gdb, matrices, STOP + [
        "matrix disable glm", "print world", "print eigen_world", "info pretty-printer",
        "matrix world", "matrix enable glm", "print world", "disable pretty-printer global "
        "matrix;glm", "print world", "matrix enable glm", "print world", "matrix disable nosuch"])
    assert ("matrix: glm disabled: its types show as the debugger shows them (`matrix enable "
            "glm` turns it back on)") in lines
    assert "matrix: glm enabled: its types show as transforms" in lines
    values = [line for line in lines if line.startswith("$")]
    # GDB's own output while disabled, by our command or by GDB's, the summary after
    assert values[0].startswith("$1 = {value = {")
    assert values[1] == "$2 = " + WORLD  # eigen stays
    assert values[2:] == ["$3 = " + WORLD, values[3], "$5 = " + WORLD]
    assert values[3].startswith("$4 = {value = {")
    assert "    glm [disabled]" in lines  # what `disable pretty-printer` shows
    assert "  summary:     " + WORLD in lines  # the command reads a disabled family
    assert errors.splitlines()[-1].startswith(
        "unknown family 'nosuch'; usage: matrix disable|enable FAMILY (FAMILY: glm, eigen,")
    help_lines, _ = run(gdb, matrices, ["help matrix"])
    assert "matrix disable FAMILY / matrix enable FAMILY" in help_lines
    assert not NO_TRACEBACK.search(errors)
