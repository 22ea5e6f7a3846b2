"""What an IDE shows: the VS Code C/C++ extension's GDB/MI sequence, and GDB 18's DAP."""

import re

import pytest

import dap_client
from gdb_clients import MI
from gdb_harness import LOAD, NO_TRACEBACK, SYSTEM_PRINTERS, USER_TYPE, environment, support

EXPECTED = support.expectations("matrices.cpp")
WORLD = dict(EXPECTED)["world"]
WORLD_CHILDREN = [("translation", "(1, 2, 3)"), ("rotation", "(0°, 0°, 30°)"),
                  ("scale", "(2, 3, 4)"), ("quaternion", "(0.965926, 0, 0, 0.258819)"),
                  ("row0", "(1.73205, -1.5, 0, 1)"), ("row1", "(1, 2.59808, 0, 2)"),
                  ("row2", "(0, 0, 4, 3)"), ("row3", "(0, 0, 0, 1)")]
# the launch.json setupCommands the README gives; non-MI ones are wrapped as the extension does
SETUP = ["-enable-pretty-printing"] + [
    '-interpreter-exec console "%s"' % command for command in
    list(SYSTEM_PRINTERS) + ["source " + LOAD, "matrix register " + USER_TYPE]]


def _major(gdb):
    from subprocess import run
    first = run([gdb, "--version"], capture_output=True, text=True).stdout.splitlines()[0]
    return int(re.search(r"(\d+)\.\d+", first.split(")")[-1]).group(1))


def _stopped_session(gdb, program):
    """GDB/MI set up as the extension does, stopped in stop_here()."""
    session = MI(gdb)
    for command in SETUP + ['-interpreter-exec console "set pagination off"',
                            "-file-exec-and-symbols " + program,
                            "-break-insert -f stop_here"]:
        result_class, _ = session.send(command)
        assert result_class == "done", (command, session.log[-3:])
    assert session.send("-exec-run")[0] == "running"
    stopped = session.wait_for("*stopped")
    assert stopped["reason"] == "breakpoint-hit"
    session.thread = stopped["thread-id"]
    return session


@pytest.fixture
def mi_session(gdb, matrices):
    session = _stopped_session(gdb, matrices)
    yield session
    session.close()


def _variables(session, frame):
    """What the Variables view does for one frame: list the locals, a varobj for each."""
    result_class, listing = session.send("-stack-list-variables --thread %s --frame %d 0"
                                         % (session.thread, frame))
    assert result_class == "done"
    shown = {}
    for variable in listing["variables"]:
        shown[variable["name"]] = _varobj(session, variable["name"], frame)
    return shown


def _varobj(session, expression, frame=1):
    result_class, varobj = session.send('-var-create --thread %s --frame %d - * "%s"'
                                        % (session.thread, frame, expression))
    assert result_class == "done", (expression, varobj)
    return varobj


def _children(session, varobj):
    result_class, listing = session.send("-var-list-children --simple-values %s 0 1000"
                                         % varobj["name"])
    assert result_class == "done", listing
    return [(child["child"]["exp"], child["child"].get("value"))
            for child in listing.get("children", [])]


def test_mi_variables_view_shows_the_summary(gdb, mi_session):
    shown = _variables(mi_session, 1)  # main, the caller of stop_here
    for name, text in EXPECTED:
        assert shown[name]["value"] == text, name
    pointer = shown["world_ptr"]["value"]
    assert re.match(r"^0x[0-9a-f]+ " + re.escape(WORLD) + "$", pointer), pointer
    assert shown["plain"]["value"] == "{...}" and shown["plain"]["numchild"] == "1"  # public
    assert shown["not_a_matrix"]["value"] == "[16]"
    if _major(gdb) >= 16:  # the summary and the parts on expand
        assert shown["world"].get("dynamic") == "1"
        assert _children(mi_session, shown["world"]) == WORLD_CHILDREN
        assert _children(mi_session, shown["world_ptr"]) == WORLD_CHILDREN
    else:  # GDB 13: a printer with children would read "{...}"; the summary it is
        assert shown["world"]["numchild"] == "0"
        assert shown["world"].get("has_more", "0") == "0"
    log = mi_session.console_log()
    assert not NO_TRACEBACK.search(log), log


def test_mi_watch_hover_and_the_raw_numbers(gdb, mi_session):
    assert _varobj(mi_session, "several[1]")["value"] == dict(EXPECTED)["mirror"]
    assert _varobj(mi_session, "*world_ptr")["value"] == WORLD
    assert _varobj(mi_session, "$matrix_translation(world, 2)")["value"] == "3"  # a Watch
    # the raw numbers: a member is no matrix, and print/r in the Debug Console
    raw = _varobj(mi_session, "world.value")
    assert raw["numchild"] == "4"
    columns = _children(mi_session, raw)
    assert [name for name, _ in columns] == ["0", "1", "2", "3"]
    result_class, _ = mi_session.send('-interpreter-exec --thread %s --frame 1 console '
                                      '"print/r world"' % mi_session.thread)
    assert result_class == "done"
    assert "{value = {{{x = 1.73205078" in mi_session.console_log()
    assert not NO_TRACEBACK.search(mi_session.console_log())


def test_mi_unreadable_memory_shows_its_marker(gdb, bad_input):
    """What the extension sees at each stop: -var-create (it never sends -var-update).

    After a -var-update GDB itself blanks a reference or dereference whose memory
    cannot be read, without asking any printer (README, Known limits); a pointer
    keeps its marker, and a varobj created again shows the marker again.
    """
    marker = "<matrix: cannot read 64 bytes at 0x10>"
    session = _stopped_session(gdb, bad_input)
    try:
        created = {expression: _varobj(session, expression)
                   for expression in ("dangling_ref", "*dangling", "dangling")}
        assert created["dangling_ref"]["type"] == "glm::mat4 &"
        shown = {expression: varobj["value"] for expression, varobj in created.items()}
        assert shown == {"dangling_ref": marker, "*dangling": marker,
                         "dangling": "0x10 " + marker}
        for expression, varobj in created.items():
            assert session.send("-var-evaluate-expression " + varobj["name"]) == \
                ("done", {"value": shown[expression]}), expression
        assert session.send("-var-update --all-values *")[0] == "done"
        pointer = created["dangling"]["name"]
        assert session.send("-var-evaluate-expression " + pointer) == \
            ("done", {"value": "0x10 " + marker})
        # the next stop in VS Code: every varobj deleted and created again
        for varobj in created.values():
            assert session.send("-var-delete " + varobj["name"])[0] == "done"
        assert {expression: _varobj(session, expression)["value"] for expression in shown} == \
            shown
        assert not NO_TRACEBACK.search(session.console_log())
    finally:
        session.close()


def test_dap_variables_show_the_summary_and_expand(gdb18, matrices):
    session = dap_client.DapClient(
        [gdb18, "-i", "dap", "-nx", "-iex", "set debuginfod enabled off"] +
        [word for command in list(SYSTEM_PRINTERS) + ["source " + LOAD,
                                                      "matrix register " + USER_TYPE]
         for word in ("-iex", command)], env=environment())
    try:
        session.request("initialize", {"clientID": "pytest", "adapterID": "gdb",
                                       "linesStartAt1": True, "columnsStartAt1": True,
                                       "supportsVariableType": True})
        launch = session.send("launch", {"program": matrices, "cwd": support.ROOT})
        session.event("initialized")
        session.request("setFunctionBreakpoints", {"breakpoints": [{"name": "stop_here"}]})
        session.request("configurationDone")
        session.response(launch)  # raises unless it succeeded
        stopped = session.event("stopped")
        frames = session.request("stackTrace", {"threadId": stopped["threadId"]})
        main = [frame for frame in frames["stackFrames"] if frame["name"].startswith("main")][0]
        scopes = session.request("scopes", {"frameId": main["id"]})["scopes"]
        local = [scope for scope in scopes if scope["name"] == "Locals"][0]
        listing = session.request("variables", {"variablesReference": local["variablesReference"]})
        variables = {variable["name"]: variable for variable in listing["variables"]}
        for name, text in EXPECTED:
            assert variables[name]["value"] == text, name
        world = variables["world"]
        assert world["variablesReference"] > 0
        children = session.request("variables",
                                   {"variablesReference": world["variablesReference"]})
        assert [(child["name"], child["value"]) for child in children["variables"]] == \
            WORLD_CHILDREN
        assert variables["plain"]["variablesReference"] > 0
        # a std::vector of matrices: libstdc++'s printer (the recipe's auto-load lines), then ours
        many = variables["many"]
        assert many["value"] == "std::vector of length 2, capacity 2", many
        elements = session.request("variables",
                                   {"variablesReference": many["variablesReference"]})
        assert [(child["name"], child["value"]) for child in elements["variables"]] == \
            [("[0]", WORLD), ("[1]", dict(EXPECTED)["mirror"])]
        assert not NO_TRACEBACK.search(session.output())
    finally:
        session.close()


def test_mi_pointer_to_a_look_alike_keeps_gdbs_own_value(gdb):
    """In an IDE's view a pointer to a type read by its structure shows the address and
    the summary only where the numbers form a transform; a look-alike's pointer stays
    GDB's own address, as the look-alike itself keeps GDB's own display."""
    session = _stopped_session(gdb, support.build("composites.cpp"))
    try:
        godot = _varobj(session, "&godot")["value"]
        assert godot == "%s %s" % (godot.split(" ", 1)[0], dict(support.expectations(
            "composites.cpp"))["godot"]), godot
        for name in ("plain_zero_pose", "plain_sheared", "plain_unrotated"):
            shown = _varobj(session, "&" + name)["value"]
            assert re.match(r"^0x[0-9a-f]+$", shown), (name, shown)
        assert not NO_TRACEBACK.search(session.console_log())
    finally:
        session.close()
