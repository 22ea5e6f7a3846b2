"""LLDB formatters that show 4x4 transforms as translation, rotation and scale.

Load with ``command script import DIR/lldb_formatters`` (in ~/.lldbinit, or
in ``initCommands`` of a VS Code launch.json for lldb-dap and CodeLLDB).
``__lldb_init_module`` puts every summary and synthetic provider into one
type category, ``matrix``, enabled on load, and adds the ``matrix``
command.  Importing again re-registers the same names: harmless.

Glue only: this package finds a value's bytes and hands them to the
debugger-neutral glue, ``debugger_common``, and the math,
``matrix_decompose``, which live beside it.
"""

import importlib.util
import os
import sys

_PARENT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORE_PACKAGES = ("matrix_decompose", "debugger_common")


def _load_core_beside_us():
    """Import our shared packages from this package's own directory, by path.

    ``command script import DIR/lldb_formatters`` inserts DIR near the front
    of the debugger's sys.path.  When DIR is another Python's site-packages
    (a virtualenv, pyenv), its packages -- built for another interpreter --
    would shadow the debugger's own, so DIR is moved to the end and the math
    and the glue are loaded from beside us, whichever Python we were
    installed into.
    """
    if _PARENT in sys.path[:-1]:
        sys.path.remove(_PARENT)
        sys.path.append(_PARENT)
    for name in CORE_PACKAGES:
        if name in sys.modules:
            continue
        init = os.path.join(_PARENT, name, "__init__.py")
        if not os.path.isfile(init):
            continue  # installed apart from us: the plain import finds it
        spec = importlib.util.spec_from_file_location(
            name, init, submodule_search_locations=[os.path.dirname(init)])
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        try:
            spec.loader.exec_module(module)
        except BaseException:
            del sys.modules[name]
            raise


_load_core_beside_us()


def __lldb_init_module(debugger, internal_dict):
    from . import commands, registration  # noqa: F401 (LLDB resolves the command class by name)
    registration.register_all(debugger, __name__)
