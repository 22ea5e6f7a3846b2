"""Registering the providers with LLDB: one category, ``matrix``, and the ``matrix`` command.

Catalog types are matched by anchored regular expressions on the type name
(the catalog's BUILTIN_PATTERNS), user registrations by one Python
recognizer that asks the catalog (LLDB 16+; a regex each before), all in
one category, so ``type category disable matrix`` turns everything off at
once.  Registering through the SB API (not ``type summary add`` command
lines) keeps regexes free of shell-style quoting and prints nothing.
"""

import functools
import locale
import os
import subprocess

import lldb

from debugger_common import catalog, readout, registrations, walker
from debugger_common.settings import SETTINGS

CATEGORY = "matrix"

# what `type summary add` does by default: cascade through typedefs, and
# show the summary alone on the command line (IDEs expand the children)
_SUMMARY_OPTIONS = lldb.eTypeOptionCascade | lldb.eTypeOptionHideChildren
# Arrays (`type summary add -e`): a summary that hides children would make
# LLDB 16 print a struct holding a float[16] that is no transform on one
# line, the array as "float[16] @ 0x...": showing children leaves such
# values exactly as LLDB prints them without us.
_ARRAY_SUMMARY_OPTIONS = lldb.eTypeOptionCascade
_SYNTHETIC_OPTIONS = lldb.eTypeOptionCascade
# The parts' types where LLDB has no one-line text of its own (its vector
# category gives float[4] one): IDE views would show "float[3]".  The
# summary returns "" for every array that is not a part; "one-liner" keeps
# such arrays printed as LLDB prints them, ([0] = 1, [1] = 2, [2] = 3).
PART_PATTERNS = (r"^(float|double) ?\[[123]\]$", r"^double ?\[4\]$")
_PART_SUMMARY_OPTIONS = lldb.eTypeOptionCascade | lldb.eTypeOptionShowOneLiner

_module = "lldb_formatters"


def category(debugger):
    found = debugger.GetCategory(CATEGORY)
    if not found.IsValid():
        found = debugger.CreateCategory(CATEGORY)
    return found


def add_matrix_pattern(debugger, pattern, family):
    """Summary and synthetic children for every type whose name matches ``pattern``."""
    _add_formatters(debugger, lldb.SBTypeNameSpecifier(pattern, True), family)


def _add_formatters(debugger, specifier, family):
    _matrix_specifiers[(specifier.GetName(), specifier.GetMatchType())] = (specifier, family)
    if family in _disabled():
        return
    matrix = category(debugger)
    matrix.AddTypeSummary(specifier, _summary("matrix_summary"))
    if expandable():
        _add_synthetic(matrix, specifier)


def _disabled():
    from . import providers
    return providers.disabled_families


def _add_synthetic(matrix, specifier):
    matrix.AddTypeSynthetic(specifier, lldb.SBTypeSynthetic.CreateWithClassName(
        _module + ".providers.MatrixChildren", _SYNTHETIC_OPTIONS))


# (name, match type) -> (the specifier of every matrix formatter, its family): the ones
# whose synthetic children `matrix set children` adds or removes, and whose formatters
# `matrix disable FAMILY` takes away
_matrix_specifiers = {}
_array_specifiers = []  # the plain arrays' (a summary each; family arrays)

# The processes that show values in an IDE's variables view and load us into
# their own LLDB: lldb-dap (lldb-vscode before LLDB 18) and CodeLLDB's adapter.
IDE_ADAPTERS = ("lldb-dap", "lldb-vscode", "codelldb")


def process_name():
    """The file name of the program that embeds this LLDB ("lldb", "lldb-vscode", ...)."""
    try:
        return os.path.basename(os.readlink("/proc/self/exe"))
    except OSError:
        pass
    try:  # no /proc (macOS): ask ps
        return os.path.basename(subprocess.run(
            ["ps", "-o", "comm=", "-p", str(os.getpid())], capture_output=True, text=True,
            timeout=5).stdout.strip())
    except Exception:  # the formatters load whatever ps does
        return ""


def is_ide_adapter(name):
    return name.lower().startswith(IDE_ADAPTERS)


@functools.lru_cache(maxsize=None)
def in_ide_view():
    """True in an IDE adapter's process; asked on first need (it may start ``ps``), once."""
    return is_ide_adapter(process_name())


def expandable():
    """Whether matrices get synthetic children: ``matrix set children auto|on|off``.

    auto: in an IDE adapter's process only.  On the command line the
    summary is shown alone anyway, and a synthetic provider would cost LLDB
    a Python call for every element it prints (a vector of 10 000: twice
    the calls), for children only `frame variable m.translation` reads.
    """
    mode = SETTINGS.children
    return in_ide_view() if mode == "auto" else mode == "on"


def apply_children(debugger):
    """After ``matrix set children``: add or remove the matrices' synthetic children, and put
    the category first, where another category's catch-all synthetic children enabled after
    ours (Rust's ``.*``, which rust-lldb adds after ~/.lldbinit) cannot hide them."""
    matrix = category(debugger)
    for specifier, family in _matrix_specifiers.values():
        if expandable() and family not in _disabled():
            _add_synthetic(matrix, specifier)
        else:
            matrix.DeleteTypeSynthetic(specifier)
    apply_references(debugger)
    if matrix.GetEnabled():  # enabling puts a category before every other (LLDB 16 and 23)
        matrix.SetEnabled(False)
        matrix.SetEnabled(True)


def apply_references(debugger):
    """References and pointers to matrices: no children of their own while matrices have
    none (providers.NoChildren); with children on, what they refer to expands into its parts.

    Set again after any change of which types are matrices: adding or deleting a formatter
    empties LLDB's format cache, where the recognizer's answers are kept.
    """
    if _RECOGNIZER is None:  # LLDB<16: no recognizer to tell references to matrices
        return
    matrix = category(debugger)
    references = lldb.SBTypeNameSpecifier(_module + ".registration.is_matrix_reference",
                                          _RECOGNIZER)
    if expandable():
        matrix.DeleteTypeSynthetic(references)
    else:
        matrix.AddTypeSynthetic(references, lldb.SBTypeSynthetic.CreateWithClassName(
            _module + ".providers.NoChildren", _SYNTHETIC_OPTIONS))


def is_matrix_reference(sbtype, internal_dict=None):
    """The recognizer of references and pointers to matrices (providers.refers_to_matrix)."""
    try:
        from . import providers
        return providers.refers_to_matrix(sbtype)
    except Exception as error:
        readout.debug_trail(error)
        return False


def set_family_enabled(debugger, family, enabled):
    """`matrix enable|disable FAMILY`: a disabled family's formatters are taken out of the
    category (LLDB has no sub-categories), so its values show as LLDB shows them."""
    (_disabled().discard if enabled else _disabled().add)(family)
    matrix = category(debugger)
    for specifier, owner in list(_matrix_specifiers.values()):
        if owner != family:
            continue
        if enabled:
            _add_formatters(debugger, specifier, family)
        else:
            matrix.DeleteTypeSummary(specifier)
            matrix.DeleteTypeSynthetic(specifier)
    if family == catalog.STRUCTURE_FAMILY:
        _add_structural_types(matrix)
    if family == catalog.ARRAY_FAMILY:
        for specifier in _array_specifiers:
            if enabled:
                matrix.AddTypeSummary(specifier, _summary("matrix_summary",
                                                          _ARRAY_SUMMARY_OPTIONS))
            else:
                matrix.DeleteTypeSummary(specifier)
    apply_references(debugger)


# LLDB<16: a regex per registration.  LLDB 16+ asks a Python recognizer whether a type is a
# registered one, once per type name
# (its format cache keeps the answer): one formatter for every registration, where a regex
# per registration makes adding each one cost as much as all before it (30 000 lines: minutes)
_RECOGNIZER = getattr(lldb, "eFormatterMatchCallback", None)


def add_user_types(debugger, patterns):
    """Formatters for the user types just registered (``patterns``, anchored)."""
    if _RECOGNIZER is None:
        for pattern in patterns:
            add_matrix_pattern(debugger, pattern, catalog.USER_FAMILY)
    elif patterns:  # adding it again also empties LLDB's format cache
        _add_formatters(debugger, lldb.SBTypeNameSpecifier(
            _module + ".registration.is_user_type", _RECOGNIZER), catalog.USER_FAMILY)
        apply_references(debugger)


def is_user_type(sbtype, internal_dict=None):
    """The recognizer: is ``sbtype`` a type the user registered (and no catalog type)?"""
    return _family_of(sbtype) == catalog.USER_FAMILY


def is_structural_type(sbtype, internal_dict=None):
    """The recognizer of types read by their structure (debugger_common.structure): LLDB asks
    once per type and keeps the answer.  Their summary keeps LLDB's children, as a plain
    array's does: a candidate whose numbers are no transform shows as without us."""
    return _family_of(sbtype) == catalog.STRUCTURE_FAMILY and \
        catalog.STRUCTURE_FAMILY not in _disabled()


def _add_structural_types(matrix):
    """The structural recognizer's summary; adding it again empties LLDB's format cache, so
    its recognizer is asked anew (after `matrix enable|disable structure`)."""
    if _RECOGNIZER is not None:
        matrix.AddTypeSummary(lldb.SBTypeNameSpecifier(
            _module + ".registration.is_structural_type", _RECOGNIZER),
            _summary("matrix_summary", _ARRAY_SUMMARY_OPTIONS))


def _add_generic_names(debugger):
    """The catalog's names that other types have too (raylib's Matrix): LLDB 16+ asks the
    catalog about each type so named (a recognizer, its answer kept per type), so another
    type of that name keeps LLDB's own display; older LLDBs match them by name."""
    family = catalog.GENERIC_NAME_FAMILY
    if _RECOGNIZER is None:
        for pattern in catalog.GENERIC_PATTERNS:
            add_matrix_pattern(debugger, pattern, family)
    else:
        _add_formatters(debugger, lldb.SBTypeNameSpecifier(
            _module + ".registration.is_generic_name_type", _RECOGNIZER), family)


def is_generic_name_type(sbtype, internal_dict=None):
    """The recognizer of the catalog types whose names other types have too."""
    return _family_of(sbtype) == catalog.GENERIC_NAME_FAMILY


def _family_of(sbtype):
    try:
        from . import providers
        found = providers.matrix_type_of(sbtype)
        return found.family if found is not None else None
    except Exception as error:
        readout.debug_trail(error)
        return None


def _summary(function, options=_SUMMARY_OPTIONS):
    return lldb.SBTypeSummary.CreateWithFunctionName(
        "%s.providers.%s" % (_module, function), options)


def register_all(debugger, module_name):
    """What ``__lldb_init_module`` does; safe to repeat.

    ``module_name``.commands must be imported already: LLDB finds the
    ``matrix`` command's class by that name.
    """
    global _module
    _module = module_name
    # LLDB writes what its locale says (ASCII under LC_ALL=C): no degree sign there
    readout.set_output_encoding(locale.getpreferredencoding(False))
    for pattern in catalog.BUILTIN_PATTERNS + catalog.TYPEDEF_PATTERNS:
        add_matrix_pattern(debugger, pattern, catalog.PATTERN_FAMILIES[pattern])
    _add_generic_names(debugger)
    load_registrations(debugger)
    matrix = category(debugger)
    _add_structural_types(matrix)  # types read by their structure (debugger_common.structure)
    # plain arrays get a summary only, and keep their own children; the summary
    # function returns "" when the numbers are no transform
    _array_specifiers[:] = [lldb.SBTypeNameSpecifier(pattern, True)
                            for pattern in catalog.ARRAY_PATTERNS]
    if catalog.ARRAY_FAMILY not in _disabled():
        for specifier in _array_specifiers:
            matrix.AddTypeSummary(specifier, _summary("matrix_summary", _ARRAY_SUMMARY_OPTIONS))
    for pattern in PART_PATTERNS:
        matrix.AddTypeSummary(lldb.SBTypeNameSpecifier(pattern, True),
                              _summary("part_summary", _PART_SUMMARY_OPTIONS))
    apply_references(debugger)
    matrix.SetEnabled(True)
    result = _run(debugger, "command script add -o -c %s.commands.MatrixCommand matrix"
                  % module_name)
    return result


def load_registrations(debugger, path=None):
    """Read a registrations file (the start directory's when trusted); report, never raise.

    Returns the number of registrations read.
    """
    try:
        count, errors = registrations.load_registrations(path, trusted=lambda directory: trust_problem(
            debugger, directory), check=lambda matrix_type: check_registration(debugger, matrix_type))
    except Exception as error:  # the formatters load whatever the file holds
        count, errors = 0, [readout.error_marker(error)]
    for error in errors:  # a bad line is reported, never raised
        print("matrix: " + error)
    add_user_types(debugger, [user.pattern for user in catalog.user_types()[:count]])
    return count


def trust_problem(debugger, directory):
    """None when LLDB trusts files in the start directory, else how to make it.

    LLDB's own precedent: ``target.load-cwd-lldbinit`` says whether the
    start directory's .lldbinit is read (default: warn, and do not read it).
    """
    values = lldb.SBDebugger.GetInternalVariableValue("target.load-cwd-lldbinit",
                                                      debugger.GetInstanceName())
    if values.GetSize() and values.GetStringAtIndex(0) == "true":
        return None
    return ("LLDB reads files from the start directory only with `settings set "
            "target.load-cwd-lldbinit true` (set before the formatters load); or read the file "
            "with `matrix load FILE`")


def check_registration(debugger, matrix_type):
    """Refuse (and drop) the newest registration when its type is one LLDB knows that cannot
    hold it; the note to show with it, or None (registrations.check_registration)."""
    def known_type(name):
        target = debugger.GetSelectedTarget()
        found = target.FindFirstType(name) if target.IsValid() else None
        if found is None or not found.IsValid() or not found.GetByteSize():
            return None
        canonical = found.GetCanonicalType()
        from . import providers
        return registrations.KnownType(
            canonical.GetName(), canonical.GetByteSize(),
            lambda path: walker.member_offset(providers.TYPES, canonical, path))
    return registrations.check_registration(matrix_type, known_type)


def _run(debugger, line):
    result = lldb.SBCommandReturnObject()
    debugger.GetCommandInterpreter().HandleCommand(line, result)
    return result
