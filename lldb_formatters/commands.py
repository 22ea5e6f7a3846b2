"""The ``matrix`` command: the full report, the settings and user registrations.

    matrix EXPR [--order O] [--angles A] [--layout L] [--depth gl|d3d] [--json]
    matrix set NAME VALUE        matrix show [NAME]
    matrix register REGEX [--layout L] [--scalar float|double] [--offset N]
    matrix scan EXPR [--field MEMBER] [--count N] [--list KIND] [--limit K]
    matrix diff EXPR_A EXPR_B
    matrix load FILE
    matrix disable FAMILY        matrix enable FAMILY

The arguments are parsed, and the report written, by the core: the same
text as GDB's ``matrix`` command.
"""

import os

import lldb

from debugger_common import catalog, commands, readout
from debugger_common.settings import SETTING_DOCS, SETTINGS

from . import providers, registration

SET_USAGE = "usage: matrix set NAME VALUE (NAME: %s)" % ", ".join(SETTING_DOCS)


class MatrixCommand:
    def __init__(self, debugger, internal_dict):
        self.debugger = debugger

    def get_short_help(self):
        return "Show 4x4 transforms as translation, rotation in degrees and scale."

    def get_long_help(self):
        return commands.help_text("matrix set %s VALUE", "matrix show [%s]")

    def __call__(self, debugger, command, exe_ctx, result):
        try:
            words = command.split(None, 1)
            verb, rest = (words + ["", ""])[:2] if words else ("", "")
            if verb == "set":
                self.set(rest, result)
                if rest.split()[:1] == ["children"]:
                    registration.apply_children(debugger)
            elif verb == "show":
                self.show(rest.strip(), result)
            elif verb == "register":
                matrix_type = commands.register_command(rest)
                note = registration.check_registration(debugger, matrix_type)
                pattern = catalog.newest_user_type().pattern  # the one just registered
                registration.add_user_types(debugger, [pattern])
                result.AppendMessage(commands.registered_message(matrix_type))
                if note:
                    result.AppendMessage("matrix: " + note)
            elif verb in ("disable", "enable"):
                family = commands.parse_family_command(rest)
                registration.set_family_enabled(debugger, family, verb == "enable")
                result.AppendMessage(commands.family_message(family, verb == "enable"))
            elif verb in ("scan", "diff"):
                from . import scan
                text = scan.scan_command(debugger, rest, exe_ctx, _evaluated) if verb == "scan" \
                    else scan.diff_command(rest, exe_ctx, _evaluate)
                if text is not None:  # None: written already (an interrupted scan)
                    result.AppendMessage(text)
            elif verb == "load":
                self.load(debugger, rest.strip(), result)
            else:
                self.report(command, exe_ctx, result)
        except commands.UsageError as error:
            result.SetError(str(error))
        except Exception as error:  # a command may fail; it never shows a traceback
            result.SetError(readout.error_marker(error))

    def load(self, debugger, path, result):
        if not path:
            raise commands.UsageError("usage: matrix load FILE")
        count = registration.load_registrations(debugger, os.path.expanduser(path))
        result.AppendMessage("matrix: %d registration%s read from %s" % (
            count, "" if count == 1 else "s", path))

    def set(self, text, result):
        parts = text.split(None, 1)
        if len(parts) != 2:
            raise commands.UsageError(SET_USAGE)
        try:
            SETTINGS.set(parts[0], parts[1].strip())
        except ValueError as error:
            raise commands.UsageError(str(error)) from None
        result.AppendMessage("%s = %s" % (parts[0], SETTINGS.show(parts[0])))

    def show(self, name, result):
        names = [name] if name else list(SETTING_DOCS)
        for each in names:
            try:
                shown = SETTINGS.show(each)
            except ValueError as error:
                raise commands.UsageError(str(error)) from None
            result.AppendMessage("%s = %s" % (each, shown))

    def report(self, command, exe_ctx, result):
        expression, options, as_json = commands.parse_matrix_command(command)
        value = _evaluate(exe_ctx, expression)
        if as_json:
            result.AppendMessage(readout.json_text(_document(expression, value, options)))
            return
        if not value.IsValid() or not value.GetType().IsValid():
            raise commands.UsageError("cannot evaluate %s: %s" % (
                expression, providers.evaluation_error(value)))
        value, matrix_type, followed = providers.matrix_value(value)
        if matrix_type is None:
            raise commands.UsageError("%s is of type %s, which is not a matrix type "
                                     "(see matrix register)" % (expression, value.GetTypeName()))
        try:
            data = providers.read_matrix(value, matrix_type, followed)
        except readout.Unreadable as error:
            result.AppendMessage(str(error))
            return
        result.AppendMessage(readout.report_or_marker(matrix_type, data, SETTINGS, **options))


def _document(expression, value, options):
    """``matrix EXPR --json``'s document of the evaluated ``value``: a marker document when it
    could not be evaluated."""
    if not value.IsValid() or not value.GetType().IsValid():
        return readout.marker_document(expression, readout.marker("cannot evaluate %s: %s" % (
            expression, providers.evaluation_error(value))), "cannot-evaluate")
    type_name = value.GetTypeName()
    value, matrix_type, followed = providers.matrix_value(value)
    return readout.value_document(expression, type_name, matrix_type,
                                  lambda: providers.read_matrix(value, matrix_type, followed),
                                  SETTINGS, **options)


def _evaluate(exe_ctx, expression):
    """A variable path when it is one (works in core files too), else an expression.

    ``*p`` where the debug info has p's target type by name only, which LLDB refuses to
    dereference, is ``p``: the formatters follow the pointer (catalog.declared)."""
    value = _evaluated(exe_ctx, expression)
    if expression.startswith("*") and not (value.IsValid() and value.GetError().Success()):
        pointer = _evaluated(exe_ctx, expression[1:])
        pointer_type = pointer.GetType()
        if pointer.IsValid() and pointer_type.IsPointerType() and \
                not pointer_type.GetPointeeType().IsTypeComplete():
            return pointer
    return value


def _evaluated(exe_ctx, expression):
    """``expression``'s value, as it is (``matrix scan`` takes containers, never ``*p``)."""
    frame = exe_ctx.GetFrame()
    if frame.IsValid():
        value = frame.GetValueForVariablePath(expression)
        if value.IsValid():  # a variable, even one optimized out
            return value
        return frame.EvaluateExpression(expression)
    target = exe_ctx.GetTarget()
    if target.IsValid():
        return target.EvaluateExpression(expression)
    return lldb.SBValue()
