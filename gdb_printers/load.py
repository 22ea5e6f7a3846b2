"""``source DIR/gdb_printers/load.py``: load the matrix printers, wherever they were installed.

The package's parent directory may be a whole site-packages of another
Python (a virtualenv, pyenv): GDB's embedded Python must import our
packages (the math, the shared glue, the printers) from it, and nothing
else that might shadow GDB's own modules.  So the directory goes to the
*end* of sys.path, and our packages are imported from it explicitly first.
Sourcing this twice is harmless.
"""

import os
import sys


def _load():
    parent = os.path.dirname(os.path.dirname(os.path.abspath(os.path.realpath(__file__))))
    if parent not in sys.path:
        sys.path.insert(0, parent)
        try:
            import matrix_decompose  # noqa: F401  (ours, not another on sys.path)
            import debugger_common  # noqa: F401
            import gdb_printers  # noqa: F401
        finally:
            sys.path.remove(parent)
        sys.path.append(parent)
    import gdb_printers

    gdb_printers.register()


try:
    _load()
except Exception as error:  # a broken install must not stop GDB's start-up
    import gdb

    gdb.write("matrix printers not loaded: %s\n" % error, gdb.STDERR)
