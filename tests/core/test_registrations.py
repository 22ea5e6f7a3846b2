"""Issue 12 item 2: registrations and the `.matrix-types` file, in the core.

Anchoring, the catalog never shadowed unless a line says so, refused patterns (matching cost,
Python warnings), backslashes kept, the file read safely (regular, capped, line by line, only
from a trusted directory unless named), and registration linear in the file's length.
"""

import os
import sys
import warnings

import pytest

from debugger_common import catalog, commands, readout, registrations

EIGEN_AFFINE = "Eigen::Transform<double, 3, 2, 0>"


@pytest.fixture(autouse=True)
def no_registrations(monkeypatch):
    monkeypatch.delenv(registrations.REGISTRATIONS_ENV, raising=False)
    catalog.clear_user_types()
    yield
    catalog.clear_user_types()


def test_a_bare_word_is_anchored_and_never_shadows_the_catalog():
    catalog.register_user_type("Transform")
    assert catalog.user_types()[0].pattern == "^(?:Transform)$"
    assert catalog.classify("Transform").family == "user"
    assert catalog.classify("MyTransform") is None
    assert catalog.classify(EIGEN_AFFINE).family == "eigen"


def test_a_catalog_type_is_shadowed_only_when_the_line_says_so():
    commands.register_command("register ^Eigen::Transform<.*>$ --offset 4")
    assert catalog.classify(EIGEN_AFFINE).family == "eigen"
    commands.register_command("register ^Eigen::Transform<.*>$ --offset 4 --override-catalog")
    assert catalog.classify(EIGEN_AFFINE) == catalog.MatrixType("user", "float", (4, 4),
                                                                "column-major", 4)


def test_every_registration_change_bumps_the_generation_and_classify_sees_it():
    assert catalog.classify("Transform") is None  # cached as "not a matrix"
    before = catalog.REGISTRATIONS.generation
    catalog.register_user_type("Transform")
    assert catalog.REGISTRATIONS.generation > before
    assert catalog.classify("Transform").family == "user"
    registered = catalog.REGISTRATIONS.generation
    catalog.unregister_user_type("^(?:NotRegistered)$")  # nothing changes: no bump
    assert catalog.REGISTRATIONS.generation == registered
    catalog.unregister_user_type("^(?:Transform)$")
    assert catalog.REGISTRATIONS.generation > registered
    assert catalog.classify("Transform") is None
    catalog.register_user_type("Transform")
    cleared = catalog.REGISTRATIONS.generation
    catalog.clear_user_types()
    assert catalog.REGISTRATIONS.generation > cleared
    assert catalog.classify("Transform") is None


def test_bytes_needed_is_offset_plus_the_scalars_span():
    plain = catalog.MatrixType("user", "double", (4, 4), "column-major", 8)
    assert plain.bytes_needed == 8 + 16 * 8
    assert readout.size_problem(135, plain) == "135 bytes where 136 are needed"
    assert readout.size_problem(136, plain) is None
    picked = catalog.register_user_type("Q", kind="quaternion", offset=4)
    assert picked.bytes_needed == 4 + 4 * 4
    assert len(readout.unpack(picked, b"\0" * 20)) == 4


def test_anchored_patterns_are_kept_and_others_wrapped():
    assert catalog.compile_pattern(catalog.anchored(r"(a)\1")).fullmatch("aa")  # groups kept
    assert catalog.anchored("^Foo<.*>$") == "^Foo<.*>$"
    assert catalog.anchored("^A$|^B$") == "^(?:^A$|^B$)$"  # a top-level alternation
    assert catalog.anchored("ns::Matrix") == "^(?:ns::Matrix)$"


@pytest.mark.parametrize("pattern, reason", [
    (r"^(\w+)+$", "has a repeat inside a repeat"),
    (r"^(\w+::)*Matrix$", "has a repeat inside a repeat"),
    (r"^(?:a?a?)+$", "has a repeat inside a repeat"),
    (r"^(a|ab)*$", "has an alternation inside an unbounded repeat"),
    (r"^.*a.*b.*c$", "could try about 7e\\+10 ways"),
    ("^" + "a?" * 30 + "a" * 30 + "$", "could try about 1e\\+09 ways"),
    ("^" + "(a|a)" * 30 + "$", "could try about 1e\\+09 ways"),
    ("x" * 1001, "regex longer than 1000 characters"),
    ("", "empty regex"),
], ids=["nested", "nested-group", "nested-optional", "alternation", "three-unbounded",
                       "optionals", "alternatives", "too-long", "empty"])
def test_patterns_whose_matching_cost_could_explode_are_refused(pattern, reason):
    with pytest.raises(ValueError, match=reason.replace("(", r"\(").replace(")", r"\)")
                       if "ways" not in reason else reason):
        catalog.register_user_type(pattern)
    assert catalog.user_types() == []


def test_bounded_patterns_are_accepted():
    for pattern in (r"^Foo<.*>$", r"^ns::.*::Matrix<.*>$", r"^(Mat|Matrix)4[fd]$", r"^Hold\w+$",
                    r"^a{2,5}(bc){3}$"):
        catalog.register_user_type(pattern)
    assert len(catalog.user_types()) == 5


def test_a_regex_python_warns_about_is_refused_without_a_warning():
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        with pytest.raises(commands.UsageError, match="Possible nested set"):
            commands.register_command("register [[:alpha:]")
    assert seen == []


def test_backslashes_are_kept_and_quotes_still_group():
    commands.register_command(r"matrix register ^Hold\w+$ --offset 8")
    commands.register_command(r"register '^With Space\d$'")
    assert [user.pattern for user in catalog.user_types()] == [r"^With Space\d$", r"^Hold\w+$"]
    assert catalog.classify("HoldTransform").offset == 8


class _CountingRegex:
    def __init__(self, regex):
        self.regex, self.calls = regex, 0

    def fullmatch(self, name):
        self.calls += 1
        return self.regex.fullmatch(name)


def test_a_pattern_runs_once_per_type_name():
    catalog.register_user_type("^My.*Matrix$")
    user = catalog.newest_user_type()
    counting = _CountingRegex(user.regex)
    catalog.REGISTRATIONS._by_regex[user.pattern] = user._replace(regex=counting)
    for _ in range(100):
        catalog.classify("MyMatrix", 64)
        catalog.classify("Other", 8)
    assert counting.calls == 2


def test_plain_names_are_found_by_name_and_the_newest_registration_wins():
    catalog.register_user_type("^Mine$", offset=4)
    catalog.register_user_type("^Mi.e$", offset=8)
    assert catalog.classify("Mine").offset == 8 and catalog.classify("Mice").offset == 8
    catalog.register_user_type("Mine", offset=12)  # ^(?:Mine)$: the same name, newer
    assert catalog.classify("Mine").offset == 12
    catalog.unregister_user_type("^(?:Mine)$")
    assert catalog.classify("Mine").offset == 8
    catalog.unregister_user_type("^Mi.e$")
    assert catalog.classify("Mine").offset == 4 and catalog.classify("Mice") is None
    assert catalog.literal_name("^Foo*$") is None and catalog.literal_name(r"^Foo\*$") == "Foo*"


def _traced_lines(function):
    """How many lines of the core run while ``function`` runs (deterministic, unlike time)."""
    core = os.path.dirname(readout.__file__)
    count = [0]

    def trace(frame, event, argument):
        if not frame.f_code.co_filename.startswith(core):
            return None
        count[0] += 1
        return trace

    sys.settrace(trace)
    try:
        function()
    finally:
        sys.settrace(None)
    return count[0]


def test_registration_is_linear_in_the_file_length(tmp_path):
    def load(lines):
        path = tmp_path / ("types%d" % lines)
        path.write_text("".join("register ^Type%d$ --offset 8\n" % index for index in range(lines)))
        catalog.clear_user_types()
        work = _traced_lines(lambda: registrations.load_registrations(str(path)))
        assert len(catalog.user_types()) == lines
        return work

    small, large = load(300), load(3000)
    assert large < 12 * small, (small, large)  # quadratic registration: about 100 times


def test_only_a_regular_file_within_the_size_cap_is_read(tmp_path):
    for name, target in (("zero", "/dev/zero"), ("stdin", "/dev/stdin"),
                         ("dangling", str(tmp_path / "missing"))):
        os.symlink(target, str(tmp_path / name))
    os.mkfifo(str(tmp_path / "fifo"))
    (tmp_path / "huge").write_bytes(b"#" * (registrations.REGISTRATIONS_MAX_BYTES + 1))
    (tmp_path / "directory").mkdir()
    found = {name: registrations.load_registrations(str(tmp_path / name)) for name in
             ("zero", "stdin", "dangling", "fifo", "huge", "directory", "none")}
    assert found == {
        "zero": (0, ["%s/zero: not a regular file, not read" % tmp_path]),
        "stdin": (0, ["%s/stdin: not a regular file, not read" % tmp_path]),
        "dangling": (0, ["%s/dangling: a dangling symlink, not read" % tmp_path]),
        "fifo": (0, ["%s/fifo: not a regular file, not read" % tmp_path]),
        "huge": (0, ["%s/huge: larger than 1048576 bytes, not read" % tmp_path]),
        "directory": (0, ["%s/directory: not a regular file, not read" % tmp_path]),
        "none": (0, ["%s/none: no such file" % tmp_path]),
    }


def test_bad_lines_are_reported_and_the_others_kept(tmp_path):
    path = tmp_path / "types"
    path.write_bytes(b"# ours\nregister ^A$\n\xc3( register ^B$\nregister ^C$ --scalar half\r\n"
                     b"register ^D$\r\n")
    count, errors = registrations.load_registrations(str(path))
    assert count == 2 and [user.pattern for user in catalog.user_types()] == ["^D$", "^A$"]
    assert errors == ["%s:3: not UTF-8 (byte 0xc3 at column 1), line skipped" % path,
                      "%s:4: unknown scalar 'half' (expected float or double)" % path]


def test_the_start_directory_is_read_only_when_trusted(tmp_path, monkeypatch):
    (tmp_path / ".matrix-types").write_text("register ^A$\n")
    monkeypatch.chdir(tmp_path)
    here = os.path.realpath(str(tmp_path))
    asked = []
    count, errors = registrations.load_registrations(
        trusted=lambda directory: asked.append(directory) or "say `trust %s`" % directory)
    assert (count, asked) == (0, [here])
    assert errors == ["%s: not loaded: say `trust %s`" % (tmp_path / ".matrix-types", here)]
    assert registrations.load_registrations(trusted=lambda directory: None) == (1, [])
    # no trust check at all: not read either
    assert registrations.load_registrations()[0] == 0
    # a file the user names is trusted, wherever it is
    monkeypatch.setenv(registrations.REGISTRATIONS_ENV, str(tmp_path / ".matrix-types"))
    assert registrations.load_registrations(trusted=lambda directory: "never") == (1, [])
