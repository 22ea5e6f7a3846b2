"""Pattern safety: a user's regex on type names is checked before it ever runs.

A registration's pattern runs once per type name (the result is cached), on
names up to USER_NAME_LIMIT characters; with the limits ``check_pattern``
puts on a pattern (no nested repeats, no alternation inside an unbounded
repeat, at most MATCH_WAYS_LIMIT ways through a name), that bounds its cost.
"""

from __future__ import annotations

import re
import warnings

USER_NAME_LIMIT = 4096
PATTERN_LIMIT = 1000

try:  # the regex parser: re._parser from 3.11 (importing sre_parse there warns)
    from re import _constants as _sre, _parser as _sre_parse  # type: ignore[attr-defined]
except ImportError:  # Python 3.8 to 3.10
    import sre_constants as _sre
    import sre_parse as _sre_parse

TYPE_CHECKING = False  # typing for the type checker only (see model)
if TYPE_CHECKING:
    from typing import Any, Pattern, Tuple

    # what the standard library's regex parser makes of a pattern (its SubPattern, a sequence
    # of (opcode, argument) items): a private module, without types
    Parsed = Any

_REPEATS = tuple(getattr(_sre, name) for name in ("MAX_REPEAT", "MIN_REPEAT", "POSSESSIVE_REPEAT")
                 if hasattr(_sre, name))
_SUBPATTERNS = tuple(getattr(_sre, name) for name in ("ATOMIC_GROUP",) if hasattr(_sre, name))
_WIDE_REPEAT = 64  # a repeat bounded above this counts as unbounded


def _parse(pattern):
    return _without_warnings(_sre_parse.parse, pattern)


def _without_warnings(step, pattern):
    """``step(pattern)``; a regex error or warning becomes a ValueError, never console text.

    Python warns (FutureWarning "possible nested set") on [[:alpha:]] and the like.
    """
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        try:
            return step(pattern)
        except (re.error, FutureWarning, DeprecationWarning) as error:
            raise ValueError("bad regex %s: %s" % (pattern, error)) from None


def anchored(pattern: str) -> str:
    """``pattern`` matching whole names: itself when it is ``^...$``, else ``^(?:pattern)$``.

    The group captures nothing, so the pattern's own groups keep their numbers.
    """
    return anchor_and_parse(pattern)[0]


def anchor_and_parse(pattern: str) -> Tuple[str, Parsed]:
    """(anchored pattern, the parsed items of ``pattern``)."""
    if not isinstance(pattern, str) or not pattern:
        raise ValueError("empty regex")
    if len(pattern) > PATTERN_LIMIT:
        raise ValueError("regex longer than %d characters" % PATTERN_LIMIT)
    items = _parse(pattern)
    if len(items) >= 2 and items[0] == (_sre.AT, _sre.AT_BEGINNING) and \
            items[-1][0] == _sre.AT and items[-1][1] in (_sre.AT_END, _sre.AT_END_STRING):
        return pattern, items  # a top-level alternation would parse as one BRANCH item
    return "^(?:" + pattern + ")$", items


def check_pattern(pattern: str) -> None:
    """Refuse a regex whose matching cost could explode: raise ValueError saying why.

    Python's regex engine backtracks: ``(\\w+)+`` takes exponential time on a
    long name that almost matches.  Refused: a repeat inside a repeat, an
    alternation inside an unbounded repeat, and any pattern that could try
    more than MATCH_WAYS_LIMIT ways through a name of USER_NAME_LIMIT
    characters (an unbounded repeat ``*``, ``+``, ``{n,}`` counts as one way
    per character; ``a?`` as two; ``(a|b|c)`` as three; a sequence multiplies).
    """
    check_cost(_parse(pattern), pattern)


MATCH_WAYS_LIMIT = 10 ** 8  # two unbounded repeats over 4096 characters, and some alternatives


def check_cost(items: Parsed, pattern: str) -> None:
    ways = _ways(items, pattern, None)
    if ways > MATCH_WAYS_LIMIT:
        raise ValueError("regex %s could try about %.0e ways to match a long name (more than "
                         "%.0e: too many repeats or alternatives); simplify it"
                         % (pattern, ways, MATCH_WAYS_LIMIT))


def _ways(items, pattern, enclosing):
    """How many ways the sequence ``items`` may match, at most; ``enclosing``: the repeat it is in.

    An over-estimate, capped so that it stays a small number.
    """
    ways = 1
    for op, argument in items:
        if op in _REPEATS:
            low, high, body = argument
            wide = high == _sre.MAXREPEAT or high > _WIDE_REPEAT
            if low != high and enclosing is not None:  # (a?a?)+ is as bad as (a+)+
                raise ValueError("regex %s has a repeat inside a repeat (as in (\\w+)+), which can "
                                 "take exponential time; write it without nesting" % pattern)
            inner = _ways(body, pattern, (op, wide) if high > 1 else enclosing)
            if wide:
                ways *= USER_NAME_LIMIT * inner
            else:
                ways *= (high - low + 1) * inner ** min(high, 64)
        elif op == _sre.BRANCH:
            if enclosing is not None and enclosing[1]:
                raise ValueError("regex %s has an alternation inside an unbounded repeat (as in "
                                 "(a|ab)*), which can take exponential time" % pattern)
            ways *= sum(_ways(branch, pattern, enclosing) for branch in argument[1])
        elif op == _sre.SUBPATTERN:
            ways *= _ways(argument[-1], pattern, enclosing)
        elif op in _SUBPATTERNS:
            ways *= _ways(argument, pattern, enclosing)
        elif op in (_sre.ASSERT, _sre.ASSERT_NOT):
            ways *= _ways(argument[1], pattern, enclosing)
        elif op == _sre.GROUPREF_EXISTS:
            ways *= sum(_ways(branch, pattern, enclosing) for branch in argument[1:]
                        if branch is not None)
        ways = min(ways, MATCH_WAYS_LIMIT * 1000)
    return ways


def compile_pattern(pattern: str) -> Pattern[str]:
    """The compiled regex of an anchored, checked ``pattern``; ValueError when refused."""
    check_pattern(pattern)
    return compile_quietly(pattern)


def safe_regex(pattern: str) -> Tuple[str, Pattern[str]]:
    """(``pattern`` anchored, its compiled regex) once it passes every check; ValueError
    saying why not."""
    pattern, items = anchor_and_parse(pattern)
    check_cost(items, pattern)
    return pattern, compile_quietly(pattern)


def compile_quietly(pattern: str) -> Pattern[str]:
    return _without_warnings(re.compile, pattern)


