"""User registrations: the ``.matrix-types`` file and ``matrix load FILE``.

Each line is a ``matrix register`` command; a file is read only when it is
trusted, regular and small, and a bad line is reported with its number
while the others are kept.
"""

from __future__ import annotations

import os
import stat
from collections import namedtuple

from . import catalog
from .commands import OVERRIDE_OPTION, UsageError, register_command
from .readout import error_text, no_member, size_problem

TYPE_CHECKING = False  # typing for the type checker only (see catalog.model)
if TYPE_CHECKING:
    from typing import Callable, List, Optional, Tuple

    from .catalog import MatrixType, UserType

    # a debugger's answer to "what do you know of the type NAME": a KnownType, or None
    KnownTypeOf = Callable[[str], Optional["KnownType"]]

REGISTRATIONS_FILE = ".matrix-types"
REGISTRATIONS_ENV = "MATRIX_TYPES_FILE"

REGISTRATIONS_MAX_BYTES = 1 << 20


class KnownType(namedtuple("KnownType", "name size member_offset")):
    """What a debugger knows of a type when it is registered: ``name``, its canonical name;
    ``size``, its byte size (or None); ``member_offset(path)``, the byte offset of the member
    ``path`` ("a.b") from the value's start, or None when it has no such member."""

    __slots__ = ()


def check_registration(matrix_type: MatrixType, known_type: KnownTypeOf) -> Optional[str]:
    """After registering ``matrix_type`` (the newest registration): refuse and drop it when its
    pattern names one type that the debugger knows and that cannot hold it -- too small, or
    lacking a member the registration names; else return the note to show with it (a catalog
    type it matches keeps its reading), or None.

    ``known_type(name)`` is the debugger's: a KnownType, or None when it knows no such type
    (yet: a value shown later says what is wrong with it).
    """
    user = catalog.newest_user_type()
    assert user is not None  # ``matrix_type`` was registered last: there is a newest
    name = catalog.literal_name(user.pattern)
    known = None if name is None else known_type(name)
    if known is not None:
        missing = catalog.missing_member(matrix_type, known.member_offset)
        problem = None
        if missing is not None:
            problem = no_member(name, missing)
        elif known.size and size_problem(known.size, matrix_type):
            problem = "%s: %s" % (name, size_problem(known.size, matrix_type))
        if problem:
            catalog.unregister_user_type(user.pattern)
            raise UsageError(problem)
    return None if user.overrides else catalog_note(user, name, known)


def check_registered_size(matrix_type: MatrixType,
                          size_of: Callable[[str], Optional[int]]) -> MatrixType:
    """check_registration with only the types' sizes known: ``size_of(name)``, or None."""
    def known_type(name: str) -> Optional[KnownType]:
        size = size_of(name)
        return None if size is None else KnownType(name, size, lambda path: 0)
    check_registration(matrix_type, known_type)
    return matrix_type


def catalog_note(user: UserType, name: Optional[str],
                 known: Optional[KnownType] = None) -> Optional[str]:
    """The note for a registration without --override-catalog whose pattern matches a
    catalog type, which keeps its reading; None when it matches none that we can tell: the
    type the debugger knows by the pattern's one name, or, without it, a catalog name the
    pattern matches as it is written."""
    if known is not None:
        family = catalog.builtin_family(known.name, known.size) or \
            catalog.builtin_family(name, known.size)
        if family is None:
            return None
        shown = name if known.name == name else "%s (%s)" % (name, known.name)
        return ("%s is a catalog type (%s), which keeps its reading; add %s to read it as "
                "registered" % (shown, family, OVERRIDE_OPTION))
    families = catalog.builtin_families_matching(user.regex)
    if not families:
        return None
    return ("%s matches catalog types (%s), which keep their reading; add %s to read them as "
            "registered" % (user.pattern, ", ".join(families), OVERRIDE_OPTION))


def read_registrations_file(path: str) -> Tuple[Optional[List[bytes]], Optional[str]]:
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


def load_registrations(path: Optional[str] = None,
                       trusted: Optional[Callable[[str], Optional[str]]] = None,
                       check: Optional[Callable[[MatrixType], object]] = None
                       ) -> Tuple[int, List[str]]:
    """Register every line of the registrations file, if there is one.

    ``path``, or $MATRIX_TYPES_FILE, is a file the user named: trusted.
    Otherwise .matrix-types in the current directory is read only when
    ``trusted(directory)`` returns None; what it returns instead (how to
    trust the directory) is reported.  Lines are ``[matrix] register REGEX
    [options]``; ``#`` starts a comment.  A bad line (not UTF-8, a refused
    registration) is reported as ``FILE:N: reason`` and the others are kept.  ``check``
    (the debugger's check_registration) may refuse a registration with UsageError, or
    return a note to report the same way (a catalog type that keeps its reading).
    Returns (registered count, [error lines]); never raises.
    """
    explicit = path or os.environ.get(REGISTRATIONS_ENV)
    path = explicit or os.path.join(os.getcwd(), REGISTRATIONS_FILE)
    if not explicit:
        if not os.path.lexists(path):
            return 0, []
        refusal = _refusal(path, trusted)
        if refusal:
            return 0, ["%s: not loaded: %s" % (path, refusal)]
    lines, problem = read_registrations_file(path)
    if lines is None:
        if problem is None and explicit:
            problem = "%s: no such file" % path
        return 0, [problem] if problem else []
    count, errors = 0, []
    for number_, raw in enumerate(lines, 1):
        registered, problem = _register_line(raw, check)
        count += registered
        if problem:
            errors.append("%s:%d: %s" % (path, number_, problem))
    return count, errors


def _refusal(path, trusted):
    """Why the registrations file ``path`` found in the current directory is not read (how
    to trust its directory), or None to read it; a failing check trusts nothing."""
    try:
        return trusted(os.path.dirname(os.path.abspath(path))) if trusted else \
            "no trust check is available; name it with %s or `matrix load FILE`" % \
            REGISTRATIONS_ENV
    except Exception as error:
        return error_text(error)


def _register_line(raw, check):
    """(1 if the registrations file's line ``raw`` registered a type else 0, what to report
    about it or None): not UTF-8, a refused registration, a catalog type keeping its
    reading.  Blank lines and ``#`` comments register nothing."""
    try:
        text = raw.decode("utf-8").strip()
    except UnicodeDecodeError as problem:
        return 0, "not UTF-8 (byte 0x%02x at column %d), line skipped" % (
            raw[problem.start], problem.start + 1)
    if not text or text.startswith("#"):
        return 0, None
    try:
        matrix_type = register_command(text)
        note = check(matrix_type) if check is not None else None
    except UsageError as problem:
        return 0, str(problem)
    return 1, note if isinstance(note, str) else None  # a catalog type keeps its reading
