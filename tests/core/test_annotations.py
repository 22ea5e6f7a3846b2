"""Issue 21, item 6: the public functions of the core are annotated (parameters and return),
so `python3 -m mypy` (configured in pyproject.toml) checks what they are called with.

Public: a module-level function, or a method of a module-level class, whose name has no leading
underscore (dunder methods other than __init__ count as private here). self and cls need no
annotation. The modules checked are listed by name; NOT_YET_ANNOTATED holds the others, and
every module of the two packages is in one of the lists."""

import ast
import os

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

ANNOTATED_MODULES = [
    "matrix_decompose/__init__.py",
    "matrix_decompose/__main__.py",
    "matrix_decompose/batch.py",
    "matrix_decompose/cli.py",
    "matrix_decompose/decomposition.py",
    "matrix_decompose/diff.py",
    "matrix_decompose/document.py",
    "matrix_decompose/euler.py",
    "matrix_decompose/formatting.py",
    "matrix_decompose/kinds.py",
    "matrix_decompose/layout.py",
    "matrix_decompose/options.py",
    "matrix_decompose/plain_affine.py",
    "matrix_decompose/planar.py",
    "matrix_decompose/projection.py",
    "matrix_decompose/quaternion.py",
    "matrix_decompose/readings.py",
    "debugger_common/__init__.py",
    "debugger_common/readout.py",
    "debugger_common/commands.py",
    "debugger_common/registrations.py",
    "debugger_common/scan.py",
    "debugger_common/scan_records.py",
    "debugger_common/settings.py",
    "debugger_common/structure.py",
    "debugger_common/walker.py",
    "debugger_common/catalog/__init__.py",
    "debugger_common/catalog/arrays.py",
    "debugger_common/catalog/builtin.py",
    "debugger_common/catalog/model.py",
    "debugger_common/catalog/patterns.py",
    "debugger_common/catalog/registry.py",
]
# the modules of both packages not checked yet: each moves to the list above once annotated
NOT_YET_ANNOTATED = [
]


def _is_public(name):
    return name == "__init__" or not name.startswith("_")


def _public_functions(tree):
    """(qualified name, node) of each public module-level function and public method of a
    public module-level class."""
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and _is_public(node.name):
            yield node.name, node
        elif isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
            for inner in node.body:
                if isinstance(inner, (ast.FunctionDef, ast.AsyncFunctionDef)) \
                        and _is_public(inner.name):
                    yield node.name + "." + inner.name, inner


def _is_method(qualified):
    return "." in qualified


def missing_annotations(source, filename="<source>"):
    """One line per public function lacking a return annotation or with an unannotated
    parameter (the first parameter of a method, self or cls, excepted)."""
    problems = []
    for qualified, node in _public_functions(ast.parse(source, filename=filename)):
        arguments = node.args
        positional = list(getattr(arguments, "posonlyargs", [])) + list(arguments.args)
        is_static = any(getattr(d, "id", None) == "staticmethod" for d in node.decorator_list)
        if _is_method(qualified) and not is_static:
            positional = positional[1:]
        parameters = positional + list(arguments.kwonlyargs)
        parameters += [a for a in (arguments.vararg, arguments.kwarg) if a is not None]
        bare = [a.arg for a in parameters if a.annotation is None]
        if node.returns is None:
            problems.append("%s:%d %s: no return annotation" % (filename, node.lineno, qualified))
        if bare:
            problems.append("%s:%d %s: unannotated %s"
                            % (filename, node.lineno, qualified, ", ".join(bare)))
    return problems


def test_every_module_is_listed_once():
    # a new module of matrix_decompose or debugger_common lands in one of the two lists
    found = sorted(os.path.relpath(os.path.join(folder, name), ROOT).replace(os.sep, "/")
                   for package in ("matrix_decompose", "debugger_common")
                   for folder, _, names in os.walk(os.path.join(ROOT, package))
                   for name in names if name.endswith(".py"))
    assert sorted(ANNOTATED_MODULES + NOT_YET_ANNOTATED) == found


@pytest.mark.parametrize("module", ANNOTATED_MODULES)
def test_public_functions_are_annotated(module):
    path = os.path.join(ROOT, module)
    with open(path, encoding="utf-8") as handle:
        source = handle.read()
    assert missing_annotations(source, module) == []


@pytest.mark.parametrize("module", ANNOTATED_MODULES)
def test_annotations_are_not_evaluated_at_import(module):
    # Python 3.8 cannot evaluate list[int] or X | None: postponed, they are only text
    path = os.path.join(ROOT, module)
    with open(path, encoding="utf-8") as handle:
        tree = ast.parse(handle.read())
    defines_functions = any(True for _ in _public_functions(tree))
    future = [node for node in tree.body if isinstance(node, ast.ImportFrom)
              and node.module == "__future__" and any(a.name == "annotations" for a in node.names)]
    assert future or not defines_functions, module


def test_check_names_what_is_missing():
    source = ("def shown(x: int) -> int:\n    return x\n"
              "def bare(x, y: int):\n    return x\n"
              "def _private(x):\n    return x\n"
              "class Reading:\n"
              "    def __init__(self, value):\n        self.value = value\n"
              "    def summary(self) -> str:\n        return ''\n"
              "    def report(self, digits):\n        return ''\n"
              "    @staticmethod\n"
              "    def parse(text) -> 'Reading':\n        return Reading(text)\n"
              "    def __repr__(self):\n        return ''\n")
    assert missing_annotations(source) == [
        "<source>:3 bare: no return annotation",
        "<source>:3 bare: unannotated x",
        "<source>:8 Reading.__init__: no return annotation",
        "<source>:8 Reading.__init__: unannotated value",
        "<source>:12 Reading.report: no return annotation",
        "<source>:12 Reading.report: unannotated digits",
        "<source>:15 Reading.parse: unannotated text",
    ]


def test_settings_declare_one_attribute_per_setting():
    # Settings sets its attributes by name from SETTING_DOCS; the declarations the type
    # checker reads must name the same settings
    from debugger_common.settings import SETTING_DOCS, SETTINGS, Settings
    assert list(Settings.__annotations__) == list(SETTING_DOCS)
    assert all(hasattr(SETTINGS, name) for name in SETTING_DOCS)
