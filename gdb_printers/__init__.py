"""GDB pretty-printers for 4x4 transforms.

``print m`` -> ``$1 = T=(1, 2, 3) R[xyz]=(0°, 0°, 30°) S=(2, 3, 4)``.

Load with ``source DIR/gdb_printers/load.py`` (from ~/.gdbinit, ``-iex`` or an
IDE's setup commands), or ``python import gdb_printers; gdb_printers.register()``
where the package is importable.  Registering twice changes nothing.

Glue only: ``debugger_common`` classifies types and turns bytes into text, with
the math of ``matrix_decompose``; this package finds the bytes and hands GDB
the strings.
"""

_registered = False  # the commands and the registrations file: once per GDB


def register(registrations=None):
    """Install the ``matrix`` printer collection, settings, commands and functions.

    ``registrations``: the registrations file to read (default: $MATRIX_TYPES_FILE,
    else .matrix-types in the current directory, when present).
    """
    global _registered
    from . import commands, printers

    printers.install()
    if not _registered:
        commands.install()
        commands.load_registrations(registrations)
        _registered = True
    return printers.collection()


def register_type(text):
    """The ``matrix register`` command from Python: register_type("^MyTransform$ --offset 8")."""
    from . import commands

    return commands.register_type(text)
