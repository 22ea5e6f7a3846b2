"""``matrix-printers``: install the printers into ~/.gdbinit and ~/.lldbinit, and check them.

    matrix-printers install [--gdb] [--lldb]   add the one loading line per debugger
    matrix-printers uninstall                  remove exactly those lines
    matrix-printers status                     what is installed, which debuggers, does it load
    matrix-printers vscode                     launch.json configurations for this machine
                                               (or the VS Code extension: vscode/ in the repository)

Without ``--gdb``/``--lldb``, install covers the debuggers found on PATH.
The lines point at this installation's own files by absolute path, so
they work whichever Python the package was installed into.  Only the
lines it wrote are removed: the mark, and under it a line of the shape it
writes.  An existing init file is copied to a fresh
``FILE.matrix-printers-YYYYmmdd-HHMMSS-micros.bak`` before every change; a file it
must not edit (a directory, a dangling symlink, unreadable, not UTF-8,
read-only -- by its mode, even as root) is refused with one line and exit status 1,
and gets no backup.  Nothing but
``$HOME/.gdbinit``, ``$HOME/.lldbinit`` and their backups is touched.
Runs from a checkout too: ``python3 -m matrix_install``.
"""

import argparse
import datetime
import glob
import json
import os
import re
import shutil
import stat
import subprocess
import sys

PACKAGE_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MARK = "# matrix-printers: added by `matrix-printers install`, removed by `matrix-printers uninstall`"
LLDB_NAMES = ("lldb", "lldb-16", "lldb-17", "lldb-18", "lldb-19", "lldb-20", "lldb-21")
LLDB_DAP_NAMES = ("lldb-dap", "lldb-dap-18", "lldb-dap-19", "lldb-dap-20", "lldb-vscode-16",
                  "lldb-vscode-17", "lldb-vscode", "lldb-vscode-14")


def gdb_line():
    return "source " + os.path.join(PACKAGE_ROOT, "gdb_printers", "load.py")


def lldb_line():
    path = os.path.join(PACKAGE_ROOT, "lldb_formatters")
    return "command script import " + ('"%s"' % path if " " in path else path)


def init_files():
    home = os.path.expanduser("~")
    return {"gdb": (os.path.join(home, ".gdbinit"), gdb_line()),
            "lldb": (os.path.join(home, ".lldbinit"), lldb_line())}


def find_gdb():
    return shutil.which("gdb")


def _first_on_path(names):
    for name in names:
        path = shutil.which(name)
        if path:
            return path
    return None


def find_lldb():
    return _first_on_path(LLDB_NAMES)


class InstallError(Exception):
    """An init file we must not touch; the message is the one line to show."""


# the shapes of the lines we write (their paths change from one installation to another)
_OUR_LINES = {
    "gdb": re.compile(r"source (.*/)?gdb_printers/load\.py"),
    "lldb": re.compile(r'command script import ("[^"]*/lldb_formatters"|\S*/lldb_formatters)'),
}


def _read_lines(path):
    """The init file's lines, or None when there is none; InstallError for one we must not edit."""
    if os.path.islink(path) and not os.path.exists(path):
        raise InstallError("%s is a dangling symlink; fix or remove it first" % path)
    if os.path.isdir(path):
        raise InstallError("%s is a directory, not an init file" % path)
    try:
        with open(path, "rb") as handle:
            data = handle.read()
    except FileNotFoundError:
        return None
    except OSError as error:
        raise InstallError("cannot read %s: %s" % (path, error.strerror or error)) from None
    try:
        return data.decode("utf-8").splitlines()
    except UnicodeDecodeError as error:
        raise InstallError("%s is not UTF-8 (byte 0x%02x at offset %d); not changed"
                           % (path, data[error.start], error.start)) from None


def _check_writable(path):
    """InstallError for an existing init file we may not rewrite: one without write
    permission for us, or read-only by its mode (no write bit), which is refused even as
    root, whom permissions do not stop.  Asked before the backup: a refused file gets none."""
    try:
        mode = os.stat(path).st_mode
    except OSError as error:
        raise InstallError("cannot write %s: %s" % (path, error.strerror or error)) from None
    if not mode & 0o222 or not os.access(path, os.W_OK):
        raise InstallError("cannot write %s: it is read-only (mode %04o); not changed"
                           % (path, stat.S_IMODE(mode)))


def _write_lines(path, lines):
    try:
        with open(path, "w", encoding="utf-8") as handle:
            handle.write("\n".join(lines) + ("\n" if lines else ""))
    except OSError as error:
        raise InstallError("cannot write %s: %s" % (path, error.strerror or error)) from None


def _backup(path):
    """A fresh copy of ``path`` beside it, named by the time: FILE.matrix-printers-STAMP.bak."""
    for attempt in range(1000):
        # microseconds too: names sort in the order they were made
        stamp = datetime.datetime.now().strftime("%Y%m%d-%H%M%S-%f")
        backup = "%s.matrix-printers-%s.bak" % (path, stamp)
        try:
            with open(path, "rb") as source, open(backup, "xb") as target:
                shutil.copyfileobj(source, target)
            return backup
        except FileExistsError:
            continue
        except OSError as error:
            raise InstallError("cannot back up %s: %s" % (path, error.strerror or error)) from None
    raise InstallError("cannot back up %s: too many backups named %s" % (path, backup))


def _without_ours(lines, debugger):
    """``lines`` without our marks and the line we wrote under each.

    A line under a mark that is not of the shape we write (the user put their
    own there) stays; only the mark goes.
    """
    ours = _OUR_LINES[debugger]
    kept, after_mark = [], False
    for line in lines:
        if after_mark:
            after_mark = False
            if ours.fullmatch(line.strip()):
                continue
        if line == MARK:
            after_mark = True
            continue
        kept.append(line)
    return kept


def install(debugger):
    """Add the loading line for ``debugger``; return a one-line account."""
    path, line = init_files()[debugger]
    lines = _read_lines(path)
    if lines is not None and line in lines:
        return "%s: already installed in %s" % (debugger, path)
    if lines is not None:
        _check_writable(path)
    backup = _backup(path) if lines is not None else None
    new = _without_ours(lines or [], debugger) + [MARK, line]
    _write_lines(path, new)
    return "%s: added to %s: %s%s" % (debugger, path, line,
                                      " (backup: %s)" % backup if backup else "")


def uninstall(debugger):
    path, _ = init_files()[debugger]
    lines = _read_lines(path)
    if lines is None or MARK not in lines:
        return "%s: nothing to remove in %s" % (debugger, path)
    kept = _without_ours(lines, debugger)
    created_by_install = not glob.glob(glob.escape(path) + ".matrix-printers*.bak")
    _check_writable(path)
    backup = _backup(path)
    if not any(line.strip() for line in kept) and created_by_install:
        try:
            os.remove(path)
        except OSError as error:
            raise InstallError("cannot remove %s: %s" % (path, error.strerror or error)) from None
    else:
        _write_lines(path, kept)
    return "%s: removed from %s (backup: %s)" % (debugger, path, backup)


def shell_environment(environ=None):
    """The environment a debugger started from the user's shell has: ``environ`` (this
    process's) without the directories pyenv put at the front of PATH to run this Python.

    pyenv's shim runs ``pyenv exec``, which prepends its version's ``bin`` (and its own
    ``libexec`` and plugins' ``bin``) to PATH; a debugger started with that PATH embeds a
    Python that finds pyenv's ``python3`` first, takes its directory for its prefix and
    loses its own site-packages (LLDB 16: no numpy where the shell's LLDB has it).  The
    shims directory and ``$PYENV_ROOT/bin``, which the shell's PATH holds, stay.
    """
    environ = dict(os.environ if environ is None else environ)
    root = environ.get("PYENV_ROOT")
    if not root:
        return environ
    root = os.path.normpath(root)

    def added_by_pyenv(entry):
        entry = os.path.normpath(entry or ".")
        if not entry.startswith(root + os.sep):
            return False
        inside = os.path.relpath(entry, root).split(os.sep)
        return inside[0] in ("versions", "libexec") or (
            inside[0] == "plugins" and inside[-1] == "bin")

    entries = environ.get("PATH", "").split(os.pathsep)
    environ["PATH"] = os.pathsep.join(entry for entry in entries if not added_by_pyenv(entry))
    return environ


def _run(command, timeout=60):
    """``command``'s output (stdout, then stderr), run as from the user's shell."""
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout,
                              stdin=subprocess.DEVNULL, env=shell_environment())
        return done.stdout + done.stderr
    except (OSError, subprocess.TimeoutExpired) as error:
        return "error: %s" % error


def _first_line(text):
    return text.strip().splitlines()[0] if text.strip() else "?"


# for GDB's `python` and LLDB's `script`: "3.11.2; numpy 1.24.2" (matrix scan's fast path)
# or "3.11.2; no numpy (...)", printed by a second command (measured: LLDB 16 in batch mode
# drops what the command that first imports numpy prints)
_PYTHON_PROBE = ('exec("import sys\\ntry:\\n import numpy; n = \'numpy \' + numpy.__version__\\n'
                 'except Exception as e: n = \'no numpy (%s)\' % e\\n'
                 'matrix_probe = \'PYTHON \' + sys.version.split()[0] + \'; \' + n")')
_PYTHON_PRINT = "print(matrix_probe)"


def _python_line(output):
    found = [line[len("PYTHON "):] for line in output.splitlines() if line.startswith("PYTHON ")]
    return found[0] if found else _first_line(output)


def probe_gdb(gdb):
    """(version, "python version; numpy", loads) — loading checked through ~/.gdbinit as a
    user's GDB does."""
    version = _first_line(_run([gdb, "--version"]))
    python = _python_line(_run([gdb, "-nx", "-batch", "-ex", "python " + _PYTHON_PROBE,
                                "-ex", "python " + _PYTHON_PRINT]))
    listing = _run([gdb, "-batch", "-ex", "info pretty-printer"])
    # the collection's own line, not a message that merely names it ("matrix printers not
    # loaded: ...")
    loads = any(line.strip() == "matrix" for line in listing.splitlines())
    return version, python, loads, listing


def probe_lldb(lldb):
    version = _first_line(_run([lldb, "--version"]))
    python = _python_line(_run([lldb, "--no-lldbinit", "-b", "-o", "script " + _PYTHON_PROBE,
                                "-o", "script " + _PYTHON_PRINT]))
    listing = _run([lldb, "-b", "-o", "type category list"])
    loads = re.search(r"^Category: matrix\b", listing, re.M) is not None
    return version, python, loads, listing


# what a debugger says when our init line is there but loading fails (gdb_printers/load.py's
# "matrix printers not loaded: ...", a `source` or `command script import` error)
_LOAD_FAILURE = re.compile(r"not loaded|error|cannot|failed|no such file|traceback", re.I)


def load_state(loads, installed, output):
    """"yes"; "no (not installed ...)"; or "fails: REASON" -- the debugger's first line that
    says why, from ``output`` (what it printed at start-up).

    >>> load_state(False, True, "error: module importing failed: No module named 'x'")
    "fails: error: module importing failed: No module named 'x'"
    """
    if loads:
        return "yes"
    if not installed:
        return "no (not installed: `matrix-printers install` adds it)"
    reasons = [line.strip() for line in output.splitlines() if _LOAD_FAILURE.search(line)]
    return "fails: " + (reasons[0] if reasons else "the init file's line loads nothing")


def status():
    lines = ["package: %s" % PACKAGE_ROOT]
    installed = {}
    for debugger, (path, line) in init_files().items():
        try:
            installed[debugger] = line in (_read_lines(path) or [])
            state = "installed" if installed[debugger] else "not installed"
        except InstallError as error:
            installed[debugger] = False
            state = "not readable: %s" % error
        lines.append("%s init file %s: %s" % (debugger, path, state))
    for name, path, probe, what in (("gdb", find_gdb(), probe_gdb, "printers"),
                                    ("lldb", find_lldb(), probe_lldb, "formatters")):
        if path is None:
            lines.append("%s: not found" % name)
            continue
        version, python, loads, output = probe(path)
        lines.append("%s %s: %s; Python %s; %s load: %s" % (
            name, path, version, python, what,
            load_state(loads, installed.get(name, False), output)))
    return "\n".join(lines)


def vscode_configurations(program="${workspaceFolder}/build/app"):
    """launch.json configurations for the C/C++ extension (GDB), lldb-dap and CodeLLDB."""
    gdb = find_gdb() or "gdb"
    dap = _first_on_path(LLDB_DAP_NAMES) or "lldb-dap"
    return {
        "version": "0.2.0",
        "configurations": [
            {
                "name": "GDB (C/C++ extension) with matrix-printers",
                "type": "cppdbg", "request": "launch", "program": program,
                "cwd": "${workspaceFolder}", "MIMode": "gdb", "miDebuggerPath": gdb,
                "setupCommands": [
                    {"description": "Enable pretty-printing", "text": "-enable-pretty-printing",
                     "ignoreFailures": True},
                    {"description": "matrix-printers", "text": gdb_line(), "ignoreFailures": False},
                ],
            },
            {
                "name": "lldb-dap with matrix-printers",
                "type": "lldb-dap", "request": "launch", "program": program,
                "cwd": "${workspaceFolder}", "debugAdapterExecutable": dap,
                "initCommands": [lldb_line()],
            },
            {
                "name": "CodeLLDB with matrix-printers",
                "type": "lldb", "request": "launch", "program": program,
                "cwd": "${workspaceFolder}",
                "initCommands": [lldb_line()],
            },
        ],
    }


def main(argv=None):
    parser = argparse.ArgumentParser(prog="matrix-printers", description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    for name in ("install", "uninstall"):
        sub = commands.add_parser(name, help="%s the loading lines" % name)
        sub.add_argument("--gdb", action="store_true", help="only GDB (~/.gdbinit)")
        sub.add_argument("--lldb", action="store_true", help="only LLDB (~/.lldbinit)")
    commands.add_parser("status", help="what is installed where, and does it load")
    vscode = commands.add_parser("vscode", help="print launch.json configurations")
    vscode.add_argument("--program", default="${workspaceFolder}/build/app",
                        help="the program to debug (default: %(default)s)")
    args = parser.parse_args(argv)
    if args.command == "status":
        print(status())
        return 0
    if args.command == "vscode":
        print(json.dumps(vscode_configurations(args.program), indent=2))
        print("matrix-printers: or install the VS Code extension, which adds these lines to every "
              "session itself (no launch.json change): bash scripts/build-vscode-extension.sh, "
              "then code --install-extension build/matrix-printers.vsix", file=sys.stderr)
        return 0
    chosen = [name for name in ("gdb", "lldb") if getattr(args, name)]
    if not chosen:
        if args.command == "uninstall":
            chosen = ["gdb", "lldb"]
        else:
            chosen = [name for name, found in (("gdb", find_gdb()), ("lldb", find_lldb())) if found]
            if not chosen:
                print("matrix-printers: neither gdb nor lldb found on PATH; use --gdb or --lldb",
                      file=sys.stderr)
                return 2
    action = install if args.command == "install" else uninstall
    for debugger in chosen:
        try:
            print(action(debugger))
        except InstallError as error:
            print("matrix-printers: %s" % error, file=sys.stderr)
            return 1
    return 0


