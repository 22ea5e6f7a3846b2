"""Registering the providers with LLDB: one category, ``matrix``, and the ``matrix`` command.

Types are matched by anchored regular expressions on the type name -- the
catalog's BUILTIN_PATTERNS and each user registration -- so ``type category
disable matrix`` turns everything off at once.  Registering through the SB
API (not ``type summary add`` command lines) keeps regexes free of shell-style
quoting and prints nothing.
"""

import lldb

from matrix_decompose import adapter, catalog

CATEGORY = "matrix"

# Plain arrays get a summary only, and keep their own children; the summary
# function returns "" when the numbers are no transform.
ARRAY_PATTERNS = (r"^(float|double) ?\[16\]$", r"^(float|double) ?\[4\]\[4\]$",
                  r"^(float|double) ?\[3\]\[4\]$", r"^(float|double) ?\[3\]\[3\]$",
                  # a 2-D array whose element is a typedef (osg's value_type _mat[4][4]):
                  # the summary looks at the canonical element type.  Qualified names and
                  # the usual scalar typedefs only: a summary, even "", changes how LLDB
                  # lays out char[4][4]
                  r"^([A-Za-z_][A-Za-z_0-9]*::)+[A-Za-z_][A-Za-z_0-9]* ?\[4\]\[4\]$",
                  r"^(GLfloat|GLdouble|real|Real|Scalar|scalar|value_type) ?\[4\]\[4\]$") + \
    catalog.ARRAY_CLASS_PATTERNS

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
PART_PATTERNS = (r"^(float|double) ?\[3\]$", r"^double ?\[4\]$")
_PART_SUMMARY_OPTIONS = lldb.eTypeOptionCascade | lldb.eTypeOptionShowOneLiner

_module = "lldb_formatters"


def category(debugger):
    found = debugger.GetCategory(CATEGORY)
    if not found.IsValid():
        found = debugger.CreateCategory(CATEGORY)
    return found


def add_matrix_pattern(debugger, pattern):
    """Summary and synthetic children for every type whose name matches ``pattern``."""
    from . import providers
    providers.forget_types()
    matrix = category(debugger)
    matrix.AddTypeSummary(lldb.SBTypeNameSpecifier(pattern, True), _summary("matrix_summary"))
    matrix.AddTypeSynthetic(lldb.SBTypeNameSpecifier(pattern, True), lldb.SBTypeSynthetic
                            .CreateWithClassName(_module + ".providers.MatrixChildren",
                                                 _SYNTHETIC_OPTIONS))


def _summary(function, options=_SUMMARY_OPTIONS):
    return lldb.SBTypeSummary.CreateWithFunctionName(
        "%s.providers.%s" % (_module, function), options)


def register_all(debugger, module_name):
    """What ``__lldb_init_module`` does; safe to repeat."""
    global _module
    _module = module_name
    _, errors = adapter.load_registrations()
    for error in errors:  # a bad line is reported, never raised
        print("matrix: " + error)
    for pattern in catalog.BUILTIN_PATTERNS + catalog.TYPEDEF_PATTERNS:
        add_matrix_pattern(debugger, pattern)
    for user in reversed(catalog.user_types()):
        add_matrix_pattern(debugger, user.pattern)
    matrix = category(debugger)
    for pattern in ARRAY_PATTERNS:
        matrix.AddTypeSummary(lldb.SBTypeNameSpecifier(pattern, True),
                              _summary("matrix_summary", _ARRAY_SUMMARY_OPTIONS))
    for pattern in PART_PATTERNS:
        matrix.AddTypeSummary(lldb.SBTypeNameSpecifier(pattern, True),
                              _summary("part_summary", _PART_SUMMARY_OPTIONS))
    matrix.SetEnabled(True)
    from . import commands  # LLDB resolves the class by name: it must be imported
    result = _run(debugger, "command script add -o -c %s.commands.MatrixCommand matrix"
                  % module_name)
    return result


def _run(debugger, line):
    result = lldb.SBCommandReturnObject()
    debugger.GetCommandInterpreter().HandleCommand(line, result)
    return result
