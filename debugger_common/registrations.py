"""User registrations: the ``.matrix-types`` file and ``matrix load FILE``.

Each line is a ``matrix register`` command; a file is read only when it is
trusted, regular and small, and a bad line is reported with its number
while the others are kept.
"""

import os
import stat

from . import catalog
from .commands import UsageError, register_command
from .readout import error_text, size_problem

REGISTRATIONS_FILE = ".matrix-types"
REGISTRATIONS_ENV = "MATRIX_TYPES_FILE"

REGISTRATIONS_MAX_BYTES = 1 << 20


def check_registered_size(matrix_type, size_of):
    """Refuse (and drop) the newest registration, ``matrix_type``, when its pattern names one
    type that the debugger knows and that is too small for it.

    ``size_of(name)`` is the debugger's: the byte size of the type ``name``, or None when it
    knows no such type (yet: the size is then checked when a value is shown).
    """
    user = catalog.newest_user_type()
    name = catalog.literal_name(user.pattern)
    size = None if name is None else size_of(name)
    problem = size is not None and size_problem(size, matrix_type)
    if problem:
        catalog.unregister_user_type(user.pattern)
        raise UsageError("%s: %s" % (name, problem))
    return matrix_type


def read_registrations_file(path):
    """(lines as bytes, None), or (None, the one line saying why not), or (None, None): no file.

    Only a regular file of at most REGISTRATIONS_MAX_BYTES is read (a
    symlink to /dev/zero or /dev/stdin is refused, never read); opening
    does not block on a FIFO.
    """
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0)
    try:
        descriptor = os.open(path, flags)
    except FileNotFoundError:
        if os.path.lexists(path):
            return None, "%s: a dangling symlink, not read" % path
        return None, None
    except OSError as error:
        return None, "%s: cannot read: %s" % (path, error.strerror or error)
    try:
        if not stat.S_ISREG(os.fstat(descriptor).st_mode):
            return None, "%s: not a regular file, not read" % path
        chunks, size = [], 0
        while size <= REGISTRATIONS_MAX_BYTES:
            chunk = os.read(descriptor, REGISTRATIONS_MAX_BYTES + 1 - size)
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        if size > REGISTRATIONS_MAX_BYTES:
            return None, "%s: larger than %d bytes, not read" % (path, REGISTRATIONS_MAX_BYTES)
        return b"".join(chunks).split(b"\n"), None
    except OSError as error:
        return None, "%s: cannot read: %s" % (path, error.strerror or error)
    finally:
        os.close(descriptor)


def load_registrations(path=None, trusted=None, check=None):
    """Register every line of the registrations file, if there is one.

    ``path``, or $MATRIX_TYPES_FILE, is a file the user named: trusted.
    Otherwise .matrix-types in the current directory is read only when
    ``trusted(directory)`` returns None; what it returns instead (how to
    trust the directory) is reported.  Lines are ``[matrix] register REGEX
    [options]``; ``#`` starts a comment.  A bad line (not UTF-8, a refused
    registration) is reported as ``FILE:N: reason`` and the others are kept.
    Returns (registered count, [error lines]); never raises.
    """
    explicit = path or os.environ.get(REGISTRATIONS_ENV)
    path = explicit or os.path.join(os.getcwd(), REGISTRATIONS_FILE)
    if not explicit:
        if not os.path.lexists(path):
            return 0, []
        try:
            refusal = trusted(os.path.dirname(os.path.abspath(path))) if trusted else \
                "no trust check is available; name it with %s or `matrix load FILE`" % \
                REGISTRATIONS_ENV
        except Exception as error:  # a failing check trusts nothing
            refusal = error_text(error)
        if refusal:
            return 0, ["%s: not loaded: %s" % (path, refusal)]
    lines, problem = read_registrations_file(path)
    if lines is None:
        if problem is None and explicit:
            problem = "%s: no such file" % path
        return 0, [problem] if problem else []
    count, errors = 0, []
    for number_, raw in enumerate(lines, 1):
        try:
            text = raw.decode("utf-8").strip()
        except UnicodeDecodeError as problem:
            errors.append("%s:%d: not UTF-8 (byte 0x%02x at column %d), line skipped"
                          % (path, number_, raw[problem.start], problem.start + 1))
            continue
        if not text or text.startswith("#"):
            continue
        try:
            matrix_type = register_command(text)
            if check is not None:
                check(matrix_type)
            count += 1
        except UsageError as problem:
            errors.append("%s:%d: %s" % (path, number_, problem))
    return count, errors
