"""Which bytes of an optimized variable LLDB does not have.

LLDB 16 and 23 build a value whose DWARF location is a composite of
``DW_OP_piece``s, some of them empty (the compiler kept no copy of those
bytes), and fill the empty pieces with zeros; nothing in the SB API says so:
``GetError()`` succeeds, ``GetData()`` holds 64 valid-looking bytes,
``GetLocation()`` is the address of LLDB's own buffer, ``GetValueType()`` is
an ordinary local (measured on tests/fixtures/partly_optimized.cpp, clang++
-O2).  The location expression itself is printed by ``image lookup -v -a
PC`` (``location = [0x116d, 0x11b3) -> DW_OP_constu 0x3f3504f3,
DW_OP_stack_value, DW_OP_piece 0x4, DW_OP_piece 0x10, ...``); a piece with no
operation before it is empty.  This module reads that line for the values
that can have one -- a variable (or a member of one) that is not in memory --
and says whether the bytes a matrix needs fall in an empty piece.
"""

import re

import lldb

_VARIABLE = re.compile(r'^\s*Variable: .*?name = "(?P<name>[^"]*)".*?, location = '
                       r'(?P<location>.*?)(?:, decl = (?P<decl>\S+))?\s*$')
_RANGE = re.compile(r"\[(0x[0-9a-fA-F]+), (0x[0-9a-fA-F]+)\) -> ")
_PIECE = re.compile(r"^DW_OP_piece (0x[0-9a-fA-F]+|\d+)$")
_ROOT = re.compile(r"^[A-Za-z_]\w*")
_VARIABLE_TYPES = (lldb.eValueTypeVariableLocal, lldb.eValueTypeVariableArgument,
                   lldb.eValueTypeVariableGlobal, lldb.eValueTypeVariableStatic)

_cache: dict = {}  # (process stop id, pc, name, decl) -> empty byte ranges, or None
_CACHE_LIMIT = 4096


def empty_pieces(expression):
    """[(start, end)] byte ranges of the empty pieces of a DWARF location written as LLDB
    writes it ("DW_OP_constu 0x3f3504f3, DW_OP_stack_value, DW_OP_piece 0x4, DW_OP_piece
    0x10"); [] when it has no empty piece, None when it cannot tell (a bit piece)."""
    empty, position, operations = [], 0, 0
    for operation in (part.strip() for part in expression.split(", ")):
        if operation.startswith("DW_OP_bit_piece"):
            return None
        piece = _PIECE.match(operation)
        if piece is None:
            operations += 1
            continue
        size = int(piece.group(1), 0)
        if not operations:
            empty.append((position, position + size))
        position += size
        operations = 0
    return empty


def location_at(location, address):
    """The expression of a location list (``[a, b) -> EXPR, [c, d) -> EXPR``) that applies at
    the file ``address``; the location itself when it is no list; None when none applies."""
    starts = list(_RANGE.finditer(location))
    if not starts:
        return None if location.startswith("<") else location
    for index, found in enumerate(starts):
        end = starts[index + 1].start() if index + 1 < len(starts) else len(location)
        if int(found.group(1), 16) <= address < int(found.group(2), 16):
            return location[found.end():end].rstrip(", ")
    return None


def variable_locations(text, name):
    """[(location, decl)] of the variables called ``name`` in ``image lookup -v`` output."""
    found = []
    for line in text.splitlines():
        match = _VARIABLE.match(line)
        if match and match.group("name") == name:
            found.append((match.group("location"), match.group("decl")))
    return found


def _declaration(value):
    declaration = value.GetDeclaration()
    spec = declaration.GetFileSpec()
    if not declaration.IsValid() or not spec.GetFilename():
        return None
    return "%s:%d" % (spec.GetFilename(), declaration.GetLine())


def _host_address(value):
    try:
        return int(value.GetLocation() or "", 16)
    except ValueError:
        return None


def _root(value, frame):
    """(the frame variable ``value`` is part of, ``value``'s byte offset in it), or None."""
    stream = lldb.SBStream()
    if not value.GetExpressionPath(stream):
        return None
    match = _ROOT.match(stream.GetData() or "")
    if match is None:
        return None
    root = frame.FindVariable(match.group(0))
    if not root.IsValid():
        return None
    if match.end() == len(stream.GetData()):
        return root, 0
    inner, outer = _host_address(value), _host_address(root)
    if inner is None or outer is None or not 0 <= inner - outer < root.GetByteSize():
        return None
    return root, inner - outer


def _empty_ranges(root, frame):
    pc = frame.GetPCAddress()
    address = pc.GetFileAddress()
    load = frame.GetPC()
    if frame.GetFrameID() > 0:  # a return address: the call is the instruction before it
        address, load = address - 1, load - 1
    decl = _declaration(root)
    key = (frame.GetThread().GetProcess().GetStopID(), load, root.GetName(), decl)
    if key in _cache:
        return _cache[key]
    result = lldb.SBCommandReturnObject()
    interpreter = frame.GetThread().GetProcess().GetTarget().GetDebugger() \
        .GetCommandInterpreter()
    interpreter.HandleCommand("image lookup -v -a 0x%x" % load, result)
    candidates = variable_locations(result.GetOutput() or "", root.GetName())
    if decl is not None and len(candidates) > 1:
        candidates = [found for found in candidates if found[1] == decl]
    ranges = None
    if len(candidates) == 1:
        expression = location_at(candidates[0][0], address)
        ranges = empty_pieces(expression) if expression is not None else None
    if len(_cache) > _CACHE_LIMIT:
        _cache.clear()
    _cache[key] = ranges
    return ranges


def missing(value, size, start=0):
    """True when LLDB knows that some of the ``size`` bytes ``start`` bytes into ``value``
    are not there (an empty DWARF piece it shows as zeros); False when they are, or it
    cannot tell."""
    if value.GetLoadAddress() != lldb.LLDB_INVALID_ADDRESS or \
            value.GetValueType() not in _VARIABLE_TYPES:
        return False
    frame = value.GetFrame()
    if not frame.IsValid():
        return False
    found = _root(value, frame)
    if found is None:
        return False
    root, offset = found
    offset += start
    ranges = _empty_ranges(root, frame)
    return bool(ranges) and any(start < offset + size and offset < end
                                for start, end in ranges)
