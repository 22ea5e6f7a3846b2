"""Issue 22, the core's part: the commands say what happens (an unknown option, a member a
type lacks, a catalog type that keeps its reading, a family switched off), and every part of
every kind's reading is a part the LLDB formatters give a one-line text."""

import re

import pytest

from debugger_common import catalog, commands, readout, registrations

from test_reading_protocol import CASES, _bytes


@pytest.fixture(autouse=True)
def no_registrations():
    catalog.clear_user_types()
    yield
    catalog.clear_user_types()


@pytest.mark.parametrize("text, message", [
    ("world --bogus", "unknown option --bogus; usage: matrix EXPR"),
    ("world --order zyx --colour=red", "unknown option --colour"),
    ("world --order", "option --order needs a value"),
])
def test_an_unknown_option_is_named(text, message):
    with pytest.raises(commands.UsageError) as raised:
        commands.parse_matrix_command(text)
    assert str(raised.value).startswith(message)


@pytest.mark.parametrize("expression", ["m[i--]", "x-->y", "nodes[2].local", "a - -b"])
def test_expressions_with_minus_signs_are_no_options(expression):
    assert commands.parse_matrix_command(expression)[0] == expression


def test_family_commands_take_one_known_family():
    assert commands.parse_family_command(" glm ") == "glm"
    for text in ("", "glm eigen", "nosuch"):
        with pytest.raises(commands.UsageError) as raised:
            commands.parse_family_command(text)
        assert commands.FAMILY_USAGE in str(raised.value)
    assert set(catalog.FAMILIES) <= set(re.findall(r"\w+", commands.FAMILY_USAGE))
    assert "matrix disable FAMILY" in commands.help_text("set %s", "show %s")


def _known(members, size=16):
    return lambda name: registrations.KnownType(name, size, members.get)


def test_a_member_the_type_lacks_is_named_at_register_time_and_at_print_time():
    line = "^Hold1$ --kind quaternion --x nope --y y --z z --w w"
    with pytest.raises(commands.UsageError) as raised:
        registrations.check_registration(commands.register_command(line),
                                         _known({"y": 0, "z": 4, "w": 8}))
    assert str(raised.value) == "Hold1 has no member nope"
    assert catalog.user_types() == []
    # a type the debugger did not know yet: what the adapters make of it when shown
    commands.register_command(line)
    matrix_type = catalog.classify("Hold1", 16)
    unresolved = catalog.resolve(matrix_type, {"y": 0, "z": 4, "w": 8}.get)
    assert unresolved.kind == catalog.UNRESOLVED
    assert readout.kind_problem(unresolved, "Hold1") == "Hold1 has no member nope"
    assert readout.summary_or_marker(unresolved, b"") == "<matrix: the type has no member nope>"
    # a catalog type with another body is no matrix, as before
    glm_quat = catalog.classify("glm::qua<float, (glm::qualifier)0>", 16)
    assert catalog.resolve(glm_quat, {}.get) is None


@pytest.mark.parametrize("line, known, note", [
    ("^D3DXMATRIX$", None, "^D3DXMATRIX$ matches catalog types (directx), which keep their "
                           "reading; add --override-catalog to read them as registered"),
    ("^glm::.*$", None, "^glm::.*$ matches catalog types (glm), which keep their reading"),
    ("^glm::mat4$", "glm::mat<4, 4, float, (glm::qualifier)0>",
     "glm::mat4 (glm::mat<4, 4, float, (glm::qualifier)0>) is a catalog type (glm), which "
     "keeps its reading; add --override-catalog to read it as registered"),
    ("^glm::mat$", None, None),  # no real glm type is named glm::mat
    ("^Hold\\w+$", None, None),
    ("^D3DXMATRIX$ --override-catalog", None, None),
])
def test_a_registration_a_catalog_type_ignores_gets_a_note(line, known, note):
    def known_type(name):
        return registrations.KnownType(known, 64, lambda path: 0) if known else None
    found = registrations.check_registration(commands.register_command(line), known_type)
    assert found == note or (note is not None and found.startswith(note)), found


def test_a_note_from_a_file_is_reported_and_the_line_kept(tmp_path):
    path = tmp_path / "types"
    path.write_text("register ^D3DXMATRIX$\nregister ^Kept$\n")
    count, errors = registrations.load_registrations(
        str(path), check=lambda matrix_type: registrations.check_registration(
            matrix_type, lambda name: None))
    assert count == 2
    assert errors == ["%s:1: ^D3DXMATRIX$ matches catalog types (directx), which keep their "
                      "reading; add --override-catalog to read them as registered" % path]


@pytest.mark.parametrize("kind", sorted(CASES))
def test_every_part_of_every_kind_is_a_part_the_formatters_know(kind):
    name, size, values, _ = CASES[kind]
    matrix_type = catalog.resolve(catalog.classify(name, size), {
        "Rotation": 0, "Translation": 32, "Scale3D": 64, "Pitch": 0, "Yaw": 8, "Roll": 16}.get)
    data = _bytes(matrix_type.scalar, [float(v) for v in values])
    data += bytes(max(0, matrix_type.bytes_needed - len(data)))
    for label, numbers in readout.decompose_data(matrix_type, data).children():
        assert label in readout.PART_NAMES or re.fullmatch(r"row\d", label), (kind, label)
        assert 1 <= len(numbers) <= 4
