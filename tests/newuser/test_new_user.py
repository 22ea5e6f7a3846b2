"""Issue 5: a new user's first ten minutes, as they would live them.

A fresh copy of the working tree (what a clone of it would hold), a temporary HOME,
the README's main-job command, then ``pip install`` of the copy into a virtualenv and
``matrix-printers install``: from then on plain ``gdb`` and ``lldb`` (no options) show the
demo scene's matrices as summaries.
"""

import os
import shutil
import subprocess
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import support  # noqa: E402

SHIP = "T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4)"
LLDB = "lldb-16"


def copy_working_tree(destination):
    """The files a clone of this working tree would hold, as they are now: tracked and
    untracked but not ignored (``git ls-files -co --exclude-standard``), not the last
    commit -- the test checks the tree it is run in."""
    listed = subprocess.run(["git", "ls-files", "-z", "-co", "--exclude-standard"],
                            cwd=support.ROOT, capture_output=True, check=True).stdout
    for name in sorted(set(os.fsdecode(entry) for entry in listed.split(b"\0") if entry)):
        source = os.path.join(support.ROOT, name)
        if not os.path.lexists(source):  # tracked, deleted in the working tree
            continue
        target = os.path.join(destination, name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy2(source, target, follow_symlinks=False)


@pytest.fixture(scope="module")
def clone(tmp_path_factory):
    place = tmp_path_factory.mktemp("new-user")
    checkout = place / "matrix-printers"
    copy_working_tree(str(checkout))
    home = place / "home"
    home.mkdir()
    return checkout, home


def environment(home, **extra):
    env = dict(os.environ, HOME=str(home), **extra)
    env.pop("MATRIX_TYPES_FILE", None)
    return env


def test_readme_main_job_command_shows_the_demo_in_both_debuggers(clone):
    checkout, home = clone
    done = subprocess.run(["bash", "scripts/demo.sh"], cwd=checkout, env=environment(home),
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    lines = done.stdout.splitlines()
    assert "$5 = " + SHIP in lines  # GDB: print nodes[0].local
    assert "(glm::mat4) nodes[0].local = " + SHIP in lines  # LLDB: frame variable
    assert "Traceback" not in done.stdout + done.stderr
    assert not os.listdir(home)  # the demo loads the printers itself and touches no init file


@pytest.fixture(scope="module")
def installed(clone, tmp_path_factory):
    checkout, home = clone
    venv = tmp_path_factory.mktemp("venv") / "env"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    subprocess.run([str(venv / "bin" / "pip"), "install", "-q", str(checkout)], check=True,
                   timeout=600)
    done = subprocess.run([str(venv / "bin" / "matrix-printers"), "install"],
                          env=environment(home), capture_output=True, text=True, check=True)
    program = support.build("../../examples/scene.cpp")
    return venv, home, program, done.stdout


def test_install_writes_one_absolute_line_per_debugger(installed):
    venv, home, _, output = installed
    gdbinit = (home / ".gdbinit").read_text()
    lldbinit = (home / ".lldbinit").read_text()
    site = str(venv)
    assert [line for line in gdbinit.splitlines() if line.startswith("source ")] == [
        "source %s" % next(venv.glob("lib/python*/site-packages/gdb_printers/load.py"))]
    assert [line for line in lldbinit.splitlines() if line.startswith("command ")] == [
        "command script import %s" % next(venv.glob("lib/python*/site-packages/lldb_formatters"))]
    assert site in output


def test_plain_gdb_shows_summaries_after_install(installed):
    _, home, program, _ = installed
    done = subprocess.run(["gdb", "-batch", "-ex", "break render", "-ex", "run", "-ex", "up",
                           "-ex", "print nodes[0].local", program], env=environment(home),
                          capture_output=True, text=True, timeout=120)
    assert "$1 = " + SHIP in done.stdout.splitlines()
    assert "Traceback" not in done.stdout + done.stderr


@pytest.mark.skipif(not support.have(LLDB), reason="lldb-16 is not installed")
def test_plain_lldb_shows_summaries_after_install(installed):
    _, home, program, _ = installed
    done = subprocess.run([LLDB, "-b", "-o", "breakpoint set -n render", "-o", "run",
                           "-o", "frame select 1", "-o", "frame variable nodes[0].local",
                           program], env=environment(home), capture_output=True, text=True,
                          timeout=120)
    assert "(glm::mat4) nodes[0].local = " + SHIP in done.stdout.splitlines()
    assert "Traceback" not in done.stdout + done.stderr


def test_status_install_twice_and_uninstall(installed):
    venv, home, _, _ = installed
    tool = str(venv / "bin" / "matrix-printers")
    again = subprocess.run([tool, "install"], env=environment(home), capture_output=True,
                           text=True, check=True)
    assert "already installed" in again.stdout
    status = subprocess.run([tool, "status"], env=environment(home), capture_output=True,
                            text=True, check=True).stdout
    assert "printers load: yes" in status
    assert support.have(LLDB), "%s is missing: the README's test command installs it" % LLDB
    assert "formatters load: yes" in status
    vscode = subprocess.run([tool, "vscode"], env=environment(home), capture_output=True,
                            text=True, check=True).stdout
    import json
    configurations = json.loads(vscode)["configurations"]
    assert [c["type"] for c in configurations] == ["cppdbg", "lldb-dap", "lldb"]
    assert configurations[0]["setupCommands"][1]["text"].startswith("source " + str(venv))
    subprocess.run([tool, "uninstall"], env=environment(home), check=True, capture_output=True)
    assert not (home / ".gdbinit").exists() and not (home / ".lldbinit").exists()


def test_install_keeps_a_users_own_lines_and_backs_the_file_up(installed, tmp_path):
    venv, _, _, _ = installed
    tool = str(venv / "bin" / "matrix-printers")
    (tmp_path / ".gdbinit").write_text("set print pretty on\n")
    subprocess.run([tool, "install", "--gdb"], env=environment(tmp_path), check=True,
                   capture_output=True)
    assert (tmp_path / ".gdbinit").read_text().startswith("set print pretty on\n")
    backups = list(tmp_path.glob(".gdbinit.matrix-printers-*.bak"))
    assert [backup.read_text() for backup in backups] == ["set print pretty on\n"]
    assert not (tmp_path / ".lldbinit").exists()  # --gdb only
    subprocess.run([tool, "uninstall"], env=environment(tmp_path), check=True,
                   capture_output=True)
    assert (tmp_path / ".gdbinit").read_text() == "set print pretty on\n"
