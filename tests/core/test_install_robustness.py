"""Issue 12 item 6: `matrix-printers install/uninstall` never loses a line.

Only the lines it wrote are removed, a fresh timestamped backup precedes every change, and an
init file it must not edit is refused in one line with exit status 1 -- never a traceback.
"""

import glob
import os
import shutil
import subprocess
import sys

import pytest

import matrix_install as install

AS_ROOT = hasattr(os, "geteuid") and os.geteuid() == 0


@pytest.fixture
def home(tmp_path, monkeypatch):
    monkeypatch.setenv("HOME", str(tmp_path))
    return tmp_path


def _main(capsys, *arguments):
    status = install.main(list(arguments))
    out, err = capsys.readouterr()
    return status, out, err


def _backups(path):
    return sorted(glob.glob(str(path) + ".matrix-printers-*.bak"))


def test_a_users_line_under_our_mark_is_never_removed(home, capsys):
    init = home / ".gdbinit"
    init.write_text("%s\nsource /home/me/my-printers.py\nset print pretty on\n" % install.MARK)
    assert _main(capsys, "install", "--gdb")[0] == 0
    lines = init.read_text().splitlines()
    assert lines[:2] == ["source /home/me/my-printers.py", "set print pretty on"]
    assert lines[2:] == [install.MARK, install.gdb_line()]
    assert _main(capsys, "uninstall", "--gdb")[0] == 0
    assert init.read_text() == "source /home/me/my-printers.py\nset print pretty on\n"


def test_an_older_installations_line_is_replaced(home, capsys):
    init = home / ".lldbinit"
    init.write_text('%s\ncommand script import "/old place/lldb_formatters"\nsettings set a b\n'
                    % install.MARK)
    _main(capsys, "install", "--lldb")
    assert init.read_text() == "settings set a b\n%s\n%s\n" % (install.MARK, install.lldb_line())


def test_every_change_gets_a_fresh_backup_of_what_was_there(home, capsys):
    init = home / ".gdbinit"
    init.write_text("set print pretty on\n")
    status, out, _ = _main(capsys, "install", "--gdb")
    first = init.read_text()
    init.write_text(first + "set pagination off\n")
    _main(capsys, "uninstall", "--gdb")
    backups = _backups(init)
    assert status == 0 and len(backups) == 2 and "(backup: %s)" % backups[0] in out
    assert [open(backup).read() for backup in backups] == [
        "set print pretty on\n", first + "set pagination off\n"]
    assert init.read_text() == "set print pretty on\nset pagination off\n"


def test_a_file_install_created_is_removed_again(home, capsys):
    _main(capsys, "install", "--gdb")
    _main(capsys, "uninstall", "--gdb")
    assert not (home / ".gdbinit").exists()


def test_a_symlinked_init_file_is_edited_through_the_link(home, capsys, tmp_path):
    real = tmp_path / "dotfiles-gdbinit"
    real.write_text("set print pretty on\n")
    os.symlink(str(real), str(home / ".gdbinit"))
    _main(capsys, "install", "--gdb")
    assert os.path.islink(str(home / ".gdbinit"))
    assert real.read_text().endswith(install.gdb_line() + "\n")


def _refused(capsys, home, *arguments):
    status, out, err = _main(capsys, *arguments)
    assert status == 1 and out == "", (out, err)
    assert err.count("\n") == 1 and err.startswith("matrix-printers: "), err
    return err


def test_init_files_it_must_not_edit_are_refused_in_one_line(home, capsys):
    init = home / ".gdbinit"
    init.mkdir()
    assert "is a directory" in _refused(capsys, home, "install", "--gdb")
    assert "is a directory" in _refused(capsys, home, "uninstall", "--gdb")
    init.rmdir()
    os.symlink(str(home / "nowhere"), str(init))
    assert "is a dangling symlink" in _refused(capsys, home, "install", "--gdb")
    assert not (home / "nowhere").exists()
    os.remove(str(init))
    init.write_bytes(b"set print pretty on\n\xff\xfe\n" + install.MARK.encode() + b"\n")
    assert "is not UTF-8 (byte 0xff at offset 20)" in _refused(capsys, home, "uninstall", "--gdb")
    assert init.read_bytes().startswith(b"set print pretty on\n\xff\xfe\n")
    assert _backups(init) == []


@pytest.mark.skipif(AS_ROOT, reason="root reads and writes any file: no permission to refuse")
def test_unreadable_and_read_only_init_files_are_refused(home, capsys):
    init = home / ".gdbinit"
    init.write_text("set print pretty on\n")
    init.chmod(0o444)
    assert "cannot write" in _refused(capsys, home, "install", "--gdb")
    init.chmod(0o000)
    assert "cannot read" in _refused(capsys, home, "install", "--gdb")
    init.chmod(0o644)
    assert init.read_text() == "set print pretty on\n"


# issue 22 items 7 and 8

def test_a_read_only_init_file_is_refused_without_a_backup_even_as_root(home, capsys):
    init = home / ".lldbinit"
    init.write_text("settings set target.x86-disassembly-flavor intel\n")
    init.chmod(0o444)
    try:
        for action in ("install", "uninstall"):
            if action == "uninstall":  # a mark to remove, in a file that stays read-only
                init.chmod(0o644)
                init.write_text(install.MARK + "\n" + install.lldb_line() + "\n")
                init.chmod(0o444)
            before = init.read_text()
            err = _refused(capsys, home, action, "--lldb")
            assert "cannot write %s: it is read-only (mode 0444); not changed" % init in err
            assert init.read_text() == before
            assert _backups(init) == [], action
    finally:
        init.chmod(0o644)


def test_the_debuggers_run_without_the_directories_pyenv_put_on_path(tmp_path):
    root = str(tmp_path / "pyenv")
    shell = os.pathsep.join([root + "/plugins/pyenv-virtualenv/shims", root + "/shims",
                             root + "/bin", "/usr/local/bin", "/usr/bin"])
    added = [root + "/versions/3.11.7/bin", root + "/libexec",
             root + "/plugins/python-build/bin"]
    environ = {"PYENV_ROOT": root, "HOME": "/home/me",
               "PATH": os.pathsep.join(added + [shell])}
    assert install.shell_environment(environ) == dict(environ, PATH=shell)
    # without pyenv the environment is what it is
    plain = {"PATH": "/opt/venv/bin:/usr/bin"}
    assert install.shell_environment(plain) == plain


def _pyenv_python():
    """This Python's PYENV_ROOT when pyenv runs it (as on this project's machines), else None."""
    root = os.environ.get("PYENV_ROOT")
    here = os.path.realpath(sys.executable)
    return root if root and here.startswith(os.path.realpath(root) + os.sep) else None


@pytest.mark.skipif(_pyenv_python() is None, reason="needs a Python that pyenv runs")
def test_status_reports_numpy_as_the_shells_lldb_sees_it():
    lldb = install.find_lldb()
    if lldb is None:
        pytest.skip("no lldb on PATH")
    # LLDB 16 in batch mode drops what the command that first imports numpy prints
    probe = ["-o", "script import numpy", "-o", "script print('numpy', numpy.__version__)"]
    from_shell = subprocess.run([lldb, "--no-lldbinit", "-b"] + probe,
                                capture_output=True, text=True, timeout=120,
                                env=install.shell_environment()).stdout
    if "numpy " not in from_shell.replace("(lldb)", ""):
        pytest.skip("the shell's LLDB has no numpy")
    # pyenv's exec put this Python's directory first on PATH, as for `matrix-printers status`
    environ = dict(os.environ, PATH=os.path.dirname(sys.executable) + os.pathsep +
                   os.environ["PATH"])
    done = subprocess.run([sys.executable, "-m", "matrix_install", "status"],
                          cwd=install.PACKAGE_ROOT, capture_output=True, text=True, timeout=300,
                          env=environ)
    line = next(line for line in done.stdout.splitlines() if "formatters load" in line)
    assert "; numpy " in line and "no numpy" not in line, line


def test_status_tells_not_installed_loads_and_fails_apart(tmp_path, monkeypatch):
    """`printers load:` says which: not installed, yes, or fails with the debugger's reason."""
    if shutil.which("gdb") is None:
        pytest.skip("gdb is not installed")
    monkeypatch.setenv("HOME", str(tmp_path))
    monkeypatch.setattr(install, "find_lldb", lambda: None)
    assert "printers load: no (not installed" in install.status()
    (tmp_path / ".gdbinit").write_text(install.gdb_line() + "\n")
    assert "printers load: yes" in install.status()
    # a broken install: the init file's line is ours, but only load.py is left of the package
    # (before, `status` said "yes": GDB's "matrix printers not loaded: ..." names the word)
    broken = tmp_path / "broken"
    (broken / "gdb_printers").mkdir(parents=True)
    shutil.copy(os.path.join(install.PACKAGE_ROOT, "gdb_printers", "load.py"),
                str(broken / "gdb_printers"))
    monkeypatch.setattr(install, "PACKAGE_ROOT", str(broken))
    (tmp_path / ".gdbinit").write_text(install.gdb_line() + "\n")
    found = [line for line in install.status().splitlines() if "printers load:" in line]
    assert found and "printers load: fails: " in found[0] and "matrix_decompose" in found[0], \
        found
