"""GDB's faces of the core: ``set/show matrix NAME``, ``matrix EXPR``, ``matrix register``
and the ``$matrix_*`` convenience functions.

Each validates through the core (Settings.set, parse_matrix_command,
register_command) and reports a bad argument as a gdb.GdbError -- a
one-line message, never a traceback.
"""

import fnmatch
import os

import gdb

from debugger_common import commands, readout, registrations, walker
from debugger_common.catalog import ARRAY_MODES, FAMILIES
from matrix_decompose.euler import ANGLE_CHOICES
from matrix_decompose.projection import DEPTH_RANGES
from debugger_common.settings import CHILDREN_MODES, SETTING_DOCS, SETTINGS

from . import printers

# setting -> (gdb.Parameter class, enum values or None)
_PARAMETER_KINDS = {
    "order": (gdb.PARAM_STRING, None),
    "angles": (gdb.PARAM_ENUM, list(ANGLE_CHOICES)),
    "precision": (gdb.PARAM_ZUINTEGER, None),
    "ascii": (gdb.PARAM_BOOLEAN, None),
    "arrays": (gdb.PARAM_ENUM, list(ARRAY_MODES)),
    "depth": (gdb.PARAM_ENUM, ["auto"] + list(DEPTH_RANGES)),
    "debug": (gdb.PARAM_BOOLEAN, None),
    "children": (gdb.PARAM_ENUM, list(CHILDREN_MODES)),
}


def help_text():
    """``help matrix``: the core's text plus what only GDB has."""
    return "\n".join([
        commands.help_text("set matrix %s VALUE", "show matrix %s"),
        "",
        "Convenience functions (numbers, for breakpoint conditions and watches):",
        "  $matrix_finite(M)          1 when every number of M is finite, else 0.",
        "  $matrix_translation(M, I)  component I (0, 1, 2) of the translation.",
        "  $matrix_rotation(M, I)     Euler angle I in degrees, in the order set.",
        "  $matrix_scale(M, I)        component I of the scale.",
        "  $matrix_determinant(M)     the determinant.",
        "  $matrix_count_nonfinite(V[, N])  how many matrices of an array, vector or pointer",
        "                             (N elements) hold NaN or infinity.",
        "  e.g. break update if $matrix_finite(world) == 0",
        "",
        "print/r M shows GDB's raw output; matrix disable glm (the same as",
        "disable pretty-printer global matrix;glm) turns one family (%s) off." % " ".join(FAMILIES),
    ])


def _error(message):
    return gdb.GdbError(message)


class _Prefix(gdb.Command):
    """Matrix printer settings."""

    def __init__(self, name):
        super().__init__(name, gdb.COMMAND_DATA, gdb.COMPLETE_NONE, True)


class _ShowAll(_Prefix):
    """Show every matrix printer setting."""

    def invoke(self, argument, from_tty):
        names = list(SETTING_DOCS)
        if argument.strip():  # GDB runs a known name's own show command, not this
            raise _error("unknown setting %r (one of %s)" % (argument.strip(), ", ".join(names)))
        for name in names:
            gdb.write("matrix %s is %s.\n" % (name, SETTINGS.show(name)))


class _Setting(gdb.Parameter):
    """A core setting as a GDB parameter, validated by Settings.set."""

    def __init__(self, name, doc, parameter_class, values):
        self.setting = name
        self.set_doc = "Set matrix %s." % name
        self.show_doc = "Show matrix %s." % name
        self.__doc__ = doc
        if values is None:
            super().__init__("matrix " + name, gdb.COMMAND_DATA, parameter_class)
        else:
            super().__init__("matrix " + name, gdb.COMMAND_DATA, parameter_class, values)
        self.value = self._native(SETTINGS.show(name))
        self._last = self.value

    def _native(self, text):
        """The core's text of the setting as the value of this parameter's kind."""
        kind = _PARAMETER_KINDS[self.setting][0]
        if kind == gdb.PARAM_BOOLEAN:
            return text == "on"
        if kind == gdb.PARAM_ZUINTEGER:
            return int(text)
        return text

    def get_set_string(self):
        try:
            SETTINGS.set(self.setting, self.value)
        except (ValueError, TypeError) as error:
            self.value = self._last
            raise _error("matrix %s: %s" % (self.setting, error)) from None
        self._last = self.value
        return ""

    def get_show_string(self, shown):
        return "matrix %s is %s." % (self.setting, SETTINGS.show(self.setting))


def _matrix_of(expression_value, command):
    """(value, MatrixType) of a value the user named; GdbError when it is no matrix."""
    value, matrix_type = printers.lookup_matrix(expression_value)
    if matrix_type is None:
        raise _error("%s: %s is no matrix type (see `help matrix`, `matrix register`)"
                     % (command, expression_value.type))
    return value, matrix_type


def _matrix_data(expression):
    """(MatrixType, bytes) of the value ``matrix EXPR`` names."""
    value, matrix_type = _matrix_of(gdb.parse_and_eval(expression), "matrix")
    return matrix_type, printers.matrix_bytes(value, matrix_type)


def _document(expression, options):
    """``matrix EXPR --json``'s document: a marker document when EXPR cannot be evaluated."""
    try:
        evaluated = gdb.parse_and_eval(expression)
        type_name = str(evaluated.type)
        value, matrix_type = printers.lookup_matrix(evaluated)
    except Exception as error:  # gdb.error: no such symbol, a syntax error
        return readout.marker_document(expression, readout.marker(readout.error_text(error)),
                                       "cannot-evaluate")
    return readout.value_document(expression, type_name, matrix_type,
                                  lambda: printers.matrix_bytes(value, matrix_type), SETTINGS,
                                  **options)


class MatrixCommand(gdb.Command):
    """(documentation set from help_text() at registration)"""

    def __init__(self):
        super().__init__("matrix", gdb.COMMAND_DATA, gdb.COMPLETE_EXPRESSION, True)

    def invoke(self, argument, from_tty):
        try:
            expression, options, as_json = commands.parse_matrix_command(argument)
        except commands.UsageError as error:
            raise _error(str(error)) from None
        if as_json:
            gdb.write(readout.json_text(_document(expression, options)) + "\n")
            return
        found = printers.read_or_say_why(_matrix_data, expression)
        if found is None:
            return
        matrix_type, data = found
        printers.follow_charsets()
        gdb.write(readout.report_or_marker(matrix_type, data, SETTINGS, **options) + "\n")


class RegisterCommand(gdb.Command):
    """Show a type of your own as a matrix.

Usage: matrix register REGEX [--layout column-major|row-major] [--scalar float|double] [--offset N]
                       [--override-catalog]
Every type whose whole name (unqualified, typedefs stripped; or a typedef's own
name) REGEX matches -- ^...$ is added where missing -- is shown as 16 scalars starting N bytes into
the value; a catalog type keeps its reading unless --override-catalog.  Lines
like this in .matrix-types (current directory, when auto-load safe-path
covers it), in the file $MATRIX_TYPES_FILE names, or in a file given to
`matrix load FILE` are read too."""

    def __init__(self):
        super().__init__("matrix register", gdb.COMMAND_DATA, gdb.COMPLETE_NONE)

    def invoke(self, argument, from_tty):
        register_type(argument, say_registered=True)


def register_type(text, say_registered=False):
    """``matrix register`` from Python: the same arguments, as one string.

    Writes the note when a catalog type the registration matches keeps its reading (and,
    for the command, what it registered first, as LLDB does)."""
    try:
        matrix_type = commands.register_command(text)
        note = _check_registration(matrix_type)
    except commands.UsageError as error:
        raise _error(str(error)) from None
    if say_registered:
        gdb.write(commands.registered_message(matrix_type) + "\n")
    if note:
        gdb.write("matrix: %s\n" % note)
    return matrix_type


def _check_registration(matrix_type):
    """Refuse (and drop) the newest registration when its type is one GDB knows that cannot
    hold it; the note to show with it, or None (registrations.check_registration)."""
    return registrations.check_registration(matrix_type, _known_type)


def _known_type(name):
    """What GDB knows of the type ``name`` (registrations.KnownType), or None."""
    try:
        found = gdb.lookup_type(name).strip_typedefs().unqualified()
    except (gdb.error, RuntimeError):
        return None
    if found.code in (gdb.TYPE_CODE_STRUCT, gdb.TYPE_CODE_UNION) and not found.sizeof:
        return None  # a declaration only: no members to check
    return registrations.KnownType(
        found.tag or found.name or name, found.sizeof or None,
        lambda path: walker.member_offset(printers.GDB_TYPES, found, path))


class LoadCommand(gdb.Command):
    """Read registrations from FILE: matrix load FILE

FILE holds `matrix register` lines (as .matrix-types does); a file you
name is trusted, wherever it is."""

    def __init__(self):
        super().__init__("matrix load", gdb.COMMAND_DATA, gdb.COMPLETE_FILENAME)

    def invoke(self, argument, from_tty):
        path = argument.strip()
        if not path:
            raise _error("usage: matrix load FILE")
        count = load_registrations(os.path.expanduser(path))
        gdb.write("matrix: %d registration%s read from %s\n" % (count, "" if count == 1 else "s",
                                                                path))


class FamilyCommand(gdb.Command):
    """(documentation set in __init__)"""

    def __init__(self, verb):
        self.enabled = verb == "enable"
        self.__doc__ = ("%s one family of matrix printers: matrix %s FAMILY\n\n"
                        "The same as `%s pretty-printer global matrix;FAMILY`.  FAMILY: %s."
                        % (verb.capitalize(), verb, verb, ", ".join(FAMILIES)))
        super().__init__("matrix " + verb, gdb.COMMAND_DATA, gdb.COMPLETE_NONE)

    def invoke(self, argument, from_tty):
        try:
            family = commands.parse_family_command(argument)
        except commands.UsageError as error:
            raise _error(str(error)) from None
        printers.set_family_enabled(family, self.enabled)
        gdb.write(commands.family_message(family, self.enabled) + "\n")

    def complete(self, text, word):
        return [family for family in FAMILIES if family.startswith(word or "")]


def trust_problem(directory):
    """None when GDB's `auto-load safe-path` covers ``directory``, else how to trust it.

    As GDB does for its own files, the directory counts as given and with
    symlinks resolved: either may be covered.
    """
    safe_path = gdb.parameter("auto-load safe-path") or ""
    substitutions = {"$debugdir": (gdb.parameter("debug-file-directory") or "").split(os.pathsep),
                     "$datadir": [gdb.parameter("data-directory") or ""]}
    for entry in safe_path.split(os.pathsep):
        for variable, expansions in substitutions.items():
            if entry.startswith(variable):
                entries = [value + entry[len(variable):] for value in expansions if value]
                break
        else:
            entries = [entry]
        for each in entries:
            if each and any(_covers(os.path.expanduser(each), candidate)
                            for candidate in (directory, os.path.realpath(directory))):
                return None
    return ("%s is not in `auto-load safe-path`; trust it with `add-auto-load-safe-path %s` "
            "before the printers load, or read the file with `matrix load FILE`"
            % (directory, directory))


def _covers(entry, directory):
    """GDB's rule: ``directory`` is ``entry`` or below it (``entry`` may hold wildcards)."""
    for candidate in {entry, os.path.realpath(entry)}:
        candidate = candidate.rstrip("/") or "/"
        if candidate == "/" or directory == candidate or \
                directory.startswith(candidate + "/") or \
                fnmatch.fnmatchcase(directory, candidate) or \
                fnmatch.fnmatchcase(directory, candidate + "/*"):
            return True
    return False


def load_registrations(path=None):
    """Read the team's registrations file; report its bad lines, never raise."""
    count, errors = registrations.load_registrations(path, trusted=trust_problem,
                                                     check=_check_registration)
    for line in errors:
        gdb.write("matrix: %s\n" % line, gdb.STDERR)
    return count


class _Quantity(gdb.Function):
    """$matrix_NAME(M[, I]): one number of the matrix M."""

    def __init__(self, quantity, indexed):
        self.quantity = quantity
        self.indexed = indexed
        super().__init__("matrix_" + quantity)

    def invoke(self, *arguments):
        name = "$matrix_" + self.quantity
        usage = "%s(M, 0|1|2)" % name if self.indexed else "%s(M)" % name
        if self.indexed and len(arguments) == 1:
            raise _error("%s needs an index: %s" % (name, usage))
        if len(arguments) != (2 if self.indexed else 1):
            raise _error("%s takes %s: %s" % (name, "a matrix and an index" if self.indexed
                                                else "one matrix", usage))
        try:
            index = _index(arguments[1], name) if self.indexed else 0
            value, matrix_type = _matrix_argument(arguments[0], name)
            try:
                data = printers.matrix_bytes(value, matrix_type)
            except readout.Unreadable:
                data = b""  # the core answers 0 (finite) or NaN for what it cannot unpack
            number = readout.quantity(matrix_type, data, self.quantity, index, SETTINGS)
        except gdb.GdbError:
            raise
        except Exception as error:  # gdb.error, ValueError: one line, never a traceback
            raise _error("%s: %s" % (name, readout.error_text(error))) from None
        return int(number) if self.quantity == "finite" else number


def _index(value, name):
    """An index argument: an integer 0, 1 or 2 (2.0 is 2; 1.5 and 7 are errors)."""
    try:
        number = float(value)
    except (gdb.error, TypeError, ValueError):
        raise _error("%s: the index must be a number 0, 1 or 2, got %s" % (name, value)) \
            from None
    if number not in (0.0, 1.0, 2.0):
        raise _error("%s: index must be 0, 1 or 2, got %s" % (name, value))
    return int(number)


def _matrix_argument(value, name):
    """(value, MatrixType) of a function's argument.

    GDB passes a plain array to a convenience function as a pointer to its
    first element (float[16] -> float *, double[4][4] -> double (*)[4]):
    such a pointer is read as the 16 scalars it points at.
    """
    value_type = value.type.strip_typedefs()
    if value_type.code == gdb.TYPE_CODE_PTR:
        array = printers.decayed_array_type(value_type)
        if array is not None:
            return _matrix_of(value.cast(array.pointer()).dereference(), name)
    return _matrix_of(value, name)


_QUANTITY_DOCS = {
    "finite": "1 when every number of the matrix M is finite, else 0.",
    "translation": "Component I (0, 1, 2) of the translation of the matrix M.",
    "rotation": "Euler angle I (0, 1, 2) of M in degrees, in the order `set matrix order` gives.",
    "scale": "Component I (0, 1, 2) of the scale of the matrix M.",
    "determinant": "The determinant of the matrix M.",
}

_made = []  # the commands, parameters and functions made (kept alive with their GDB objects)


def install():
    """Create the commands, parameters and functions once per GDB."""
    if _made:
        return
    MatrixCommand.__doc__ = help_text()
    made = [MatrixCommand(), RegisterCommand(), LoadCommand(), FamilyCommand("disable"),
            FamilyCommand("enable"), _Prefix("set matrix"), _ShowAll("show matrix")]
    for name, (default, doc) in SETTING_DOCS.items():
        parameter_class, values = _PARAMETER_KINDS[name]
        made.append(_Setting(name, doc, parameter_class, values))
    for quantity in readout.QUANTITIES:
        function_class = type("MatrixFunction_" + quantity, (_Quantity,),
                              {"__doc__": _QUANTITY_DOCS[quantity]})
        made.append(function_class(quantity, quantity not in ("finite", "determinant")))
    from . import scan
    made += scan.install()
    _made.extend(made)
