"""User settings shared by both debuggers, and their documentation.

GDB exposes them as ``set matrix NAME VALUE`` / ``show matrix NAME``
(gdb.Parameter); LLDB as ``matrix set NAME VALUE`` / ``matrix show``.  Both
write into the one ``SETTINGS`` object here, validated by the same code.
"""

from __future__ import annotations

from matrix_decompose import euler, projection
from matrix_decompose.layout import normalize_layout
from matrix_decompose.options import READING_OPTIONS

from .catalog import ARRAY_MODES, ARRAY_SHAPES

TYPE_CHECKING = False  # typing for the type checker only (see catalog.model)
if TYPE_CHECKING:
    from typing import Tuple, Union

    # a setting's value: a name, a number of digits or on/off
    Value = Union[str, int, bool]


def _spelled_shapes():
    """The plain arrays' shapes as C spells them: "[16], [4][4], [3][4] and [3][3]"."""
    names = ["".join("[%d]" % count for count in dimensions) for dimensions in ARRAY_SHAPES]
    return ", ".join(names[:-1]) + " and " + names[-1]

# name -> (default, one-line documentation), in the order help lists them
SETTING_DOCS = {
    "order": READING_OPTIONS["order"],
    "angles": READING_OPTIONS["angles"],
    "precision": READING_OPTIONS["precision"],
    "ascii": READING_OPTIONS["ascii"],
    "arrays": ("auto", "Plain float/double %s arrays: auto (only when the numbers form a "
                       "transform), on, off, column-major or row-major (always, in that "
                       "layout)." % _spelled_shapes()),
    "depth": READING_OPTIONS["depth"],
    "debug": (False, "Also write the traceback of every exception the printers catch to "
                     "stderr (the marker stays one line)."),
    "children": ("auto", "Whether matrices expand into translation, rotation, scale, quaternion "
                         "and rows: auto (in IDE views -- GDB 16+ under GDB/MI, GDB's DAP, "
                         "lldb-dap/lldb-vscode, CodeLLDB -- never on the command line), on, "
                         "off."),
}

CHILDREN_MODES = ("auto", "on", "off")

# What each setting changes: "reading", the numbers a value reads as (its decomposition
# and parts: whatever caches them keys them by these settings' values); "text", only how
# the numbers are written; "view", what the debugger shows, not the numbers or their text.
SETTING_EFFECTS = {"order": "reading", "angles": "reading", "precision": "text", "ascii": "text",
                   "arrays": "reading", "depth": "reading", "debug": "view", "children": "view"}
READING_SETTINGS = tuple(name for name in SETTING_DOCS if SETTING_EFFECTS[name] == "reading")


def _boolean(value):
    if isinstance(value, bool):
        return value
    text = str(value).strip().lower()
    if text in ("on", "true", "1", "yes", "enable"):
        return True
    if text in ("off", "false", "0", "no", "disable"):
        return False
    raise ValueError("expected on or off, got %r" % (value,))


def _order(value):
    value = str(value).strip()
    euler.convention(value)
    return value


def _precision(value):
    digits = int(value)
    if not 1 <= digits <= 17:
        raise ValueError("precision must be 1 to 17, got %d" % digits)
    return digits


def _arrays(value):
    text = str(value).strip().lower()
    if text in ("auto", "on", "off"):
        return text
    try:
        layout = normalize_layout(text)
    except ValueError:
        raise ValueError("arrays must be one of %s, got %r" % (", ".join(ARRAY_MODES), value)) \
            from None
    return layout


def _depth(value):
    """auto (the type's own depth range, see catalog.DEFAULT_DEPTH), gl or d3d."""
    if str(value).strip().lower() == "auto":
        return "auto"
    return projection.normalize_depth(value)


def _children(value):
    text = str(value).strip().lower()
    if text not in CHILDREN_MODES:
        raise ValueError("children must be one of %s, got %r" % (", ".join(CHILDREN_MODES), value))
    return text


_PARSERS = {"order": _order, "angles": euler.angle_choice, "precision": _precision,
            "ascii": _boolean, "arrays": _arrays, "depth": _depth, "debug": _boolean,
            "children": _children}


def _check_name(name):
    if name not in SETTING_DOCS:
        raise ValueError("unknown setting %r (one of %s)" % (name, ", ".join(SETTING_DOCS)))


class Settings:
    """The current values; ``set(name, text)`` validates and raises ValueError with the reason."""

    # one per SETTING_DOCS name (declared for the type checker; set from the defaults)
    order: str
    angles: str
    precision: int
    ascii: bool
    arrays: str
    depth: str
    debug: bool
    children: str

    def __init__(self) -> None:
        self.reset()

    def set(self, name: str, value: object) -> Value:
        _check_name(name)
        setattr(self, name, _PARSERS[name](value))
        return getattr(self, name)

    def reading_key(self) -> Tuple[Value, ...]:
        """The values of the READING_SETTINGS: equal keys, equal readings of the same bytes."""
        return tuple([getattr(self, name) for name in READING_SETTINGS])

    def show(self, name: str) -> str:
        _check_name(name)
        value = getattr(self, name)
        if isinstance(value, bool):
            return "on" if value else "off"
        return str(value)

    def reset(self) -> None:
        """Every setting back to its default."""
        for name, (default, _) in SETTING_DOCS.items():
            setattr(self, name, default)


SETTINGS = Settings()
