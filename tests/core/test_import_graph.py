"""No import cycles among our modules, function-level imports included.

A cycle hidden by an import inside a function works until someone moves that
import to the top; walking every import statement with ``ast`` finds it first.
"""

import ast
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGES = ("matrix_decompose", "debugger_common", "matrix_install", "gdb_printers",
            "lldb_formatters")
# each package may import only the packages listed for it (and the standard library)
LAYERS = {"matrix_decompose": set(), "debugger_common": {"matrix_decompose"},
          "matrix_install": set(), "gdb_printers": {"matrix_decompose", "debugger_common", "gdb"},
          "lldb_formatters": {"matrix_decompose", "debugger_common", "lldb"}}
DEBUGGERS_AND_OURS = set(PACKAGES) | {"gdb", "lldb"}


def _modules():
    """{module name: path} of every module in our packages."""
    found = {}
    for package in PACKAGES:
        for name in sorted(os.listdir(os.path.join(ROOT, package))):
            if name.endswith(".py"):
                module = package if name == "__init__.py" else package + "." + name[:-3]
                found[module] = os.path.join(ROOT, package, name)
    return found


def _type_checking_only(tree):
    """The import statements under ``if TYPE_CHECKING:``, which only the type checker reads."""
    return {id(inner) for node in ast.walk(tree) if isinstance(node, ast.If)
            and getattr(node.test, "id", None) == "TYPE_CHECKING"
            for statement in node.body for inner in ast.walk(statement)}


def _imported(module, path, runtime_only=False):
    """Every module name an import statement of ``module`` may load (ours and others); with
    ``runtime_only``, those Python runs (not the type checker's alone)."""
    package = module if path.endswith("__init__.py") else module.rpartition(".")[0]
    with open(path, encoding="utf-8") as handle:
        tree = ast.parse(handle.read(), path)
    skipped = _type_checking_only(tree) if runtime_only else set()
    names = set()
    for node in ast.walk(tree):
        if id(node) in skipped:
            continue
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package if node.level else ""
            target = ".".join(part for part in (base, node.module) if part)
            names.add(target)
            names.update(target + "." + alias.name for alias in node.names)
    return names


def _top_level_imports():
    """{package: the top-level names its modules import}."""
    found = {package: set() for package in PACKAGES}
    for module, path in _modules().items():
        found[module.split(".")[0]].update(name.split(".")[0] for name in _imported(module, path))
    return found


def import_graph():
    """{module: the modules of ours it imports when it runs}; a module's own package is left
    out, since Python runs a package's __init__ before any of its modules whatever they
    import, and so are imports for the type checker alone (``if TYPE_CHECKING:``), which
    never run.  The layers below count those too."""
    modules = _modules()
    return {module: sorted(name for name in _imported(module, path, runtime_only=True)
                           if name in modules and name != module
                           and not module.startswith(name + "."))
            for module, path in modules.items()}


def cycles(graph):
    """Each cycle found by a depth-first walk, as [a, b, ..., a]."""
    found, state, stack = [], {}, []

    def visit(module):
        state[module] = "open"
        stack.append(module)
        for target in graph[module]:
            if state.get(target) == "open":
                found.append(stack[stack.index(target):] + [target])
            elif target not in state:
                visit(target)
        stack.pop()
        state[module] = "done"

    for module in sorted(graph):
        if module not in state:
            visit(module)
    return found


def test_the_walk_finds_a_cycle():
    assert cycles({"a": ["b"], "b": ["c"], "c": ["a"], "d": []}) == [["a", "b", "c", "a"]]
    assert cycles({"a": ["b"], "b": []}) == []


def test_the_graph_sees_function_level_imports():
    graph = import_graph()
    # decomposition imports formatting only inside its summary() and as_dict() methods
    assert "matrix_decompose.formatting" in graph["matrix_decompose.decomposition"]


def test_no_import_cycles():
    assert cycles(import_graph()) == []


def test_the_graph_leaves_out_imports_for_the_type_checker_alone():
    # kinds names Decomposition in its annotations only: decomposition imports kinds to run
    graph = import_graph()
    assert "matrix_decompose.decomposition" not in graph["matrix_decompose.kinds"]
    assert "matrix_decompose.kinds" in graph["matrix_decompose.decomposition"]


def test_each_package_imports_only_the_layers_below_it():
    """The math knows no debugger and no glue; the glue knows no debugger; the installer
    stands alone: what the README's layout section says."""
    for package, names in _top_level_imports().items():
        ours = (names & DEBUGGERS_AND_OURS) - {package}
        assert ours <= LAYERS[package], (package, sorted(ours - LAYERS[package]))


def test_the_layer_check_sees_a_violation():
    imports = _top_level_imports()
    assert "matrix_decompose" in imports["debugger_common"]
    assert "gdb" in imports["gdb_printers"] and "lldb" in imports["lldb_formatters"]
