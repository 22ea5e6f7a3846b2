"""debugger_common: what the GDB printers and the LLDB formatters share.

Debugger-neutral, standard library only, valid Python 3.8+; no ``import
gdb``/``lldb``.  The catalog of types (``catalog``), the settings
(``settings``), a value's bytes to its summary, children and markers
(``values``), the commands' arguments and help (``commands``), the user's
``.matrix-types`` (``registrations``) and ``matrix scan`` (``scan``).  The
math they call is ``matrix_decompose``.
"""
