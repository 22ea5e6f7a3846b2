"""Which compiler wrote a module's debug info, for the incomplete-type hint.

LLDB's SB API has no DW_AT_producer (SBCompileUnit has none; SBType.GetModule() of a
declared-only type is invalid in LLDB 16 and 23); g++ and clang keep the producer
strings in the module's ``.debug_str`` (DWARF 4 and 5), whose place in the file
SBSection gives.  A compressed or split .debug_str gives no producer: the hint then
names both compilers' causes.
"""

import re

import lldb

from debugger_common import readout

# "GNU C++17 12.2.0 -mtune=generic ...", "Debian clang version 14.0.6"
_PRODUCER = re.compile(rb"(?:GNU (?:C|C\+\+|Fortran|Objective)[\w+]* \d[^\0]*|"
                       rb"[^\0]*\bclang version [^\0]*)")
_LIMIT = 64 * 1024 * 1024
_by_module: dict = {}  # (path, size) -> [producer texts]


def module_producers(module):
    """The DW_AT_producer texts in ``module``'s .debug_str ([] when there is none)."""
    if module is None or not module.IsValid():
        return []
    spec = module.GetFileSpec()
    section = module.FindSection(".debug_str")
    key = (str(spec), section.GetFileByteSize() if section.IsValid() else 0)
    if key in _by_module:
        return _by_module[key]
    raw = _section_bytes(spec, section) if section.IsValid() else None
    found = [match.decode("utf-8", "replace") for match in _PRODUCER.findall(raw or b"")]
    _by_module[key] = found
    return found


def _section_bytes(spec, section):
    """The section's bytes from the module's file (LLDB 16's GetSectionData() of a section
    that is not loaded starts at the file's first byte), else from LLDB."""
    size = min(section.GetFileByteSize(), _LIMIT)
    if not size:
        return None
    try:
        with open(str(spec), "rb") as handle:
            handle.seek(section.GetFileOffset())
            raw = handle.read(size)
        if len(raw) == size:
            return raw
    except (OSError, ValueError, OverflowError):
        pass
    error = lldb.SBError()
    data = section.GetSectionData()
    raw = data.ReadRawData(error, 0, min(size, data.GetByteSize()))
    return raw if error.Success() else None


def incomplete_message(process_or_value):
    """readout.incomplete_message for the module of the selected (or the value's) frame,
    else the target's executable."""
    modules = []
    try:
        frame = process_or_value.GetFrame() if hasattr(process_or_value, "GetFrame") else \
            process_or_value.GetSelectedThread().GetSelectedFrame()
        if frame.IsValid():
            modules.append(frame.GetModule())
        target = process_or_value.GetTarget()
        if target.IsValid() and target.GetNumModules():
            modules.append(target.GetModuleAtIndex(0))
    except AttributeError:
        pass
    for module in modules:
        producers = module_producers(module)
        if producers:
            return readout.incomplete_message(producers)
    return readout.incomplete_message()
