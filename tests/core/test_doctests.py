"""The docstrings' worked examples run as doctests, so they stay true."""

import doctest
import importlib
import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGES = ("matrix_decompose", "debugger_common", "matrix_install")
MODULES = sorted(package if name == "__init__.py" else package + "." + name[:-3]
                 for package in PACKAGES for name in os.listdir(os.path.join(ROOT, package))
                 if name.endswith(".py") and name != "__main__.py")


@pytest.mark.parametrize("name", MODULES)
def test_examples_in_docstrings(name):
    module = importlib.import_module(name)
    failed, _ = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
    assert failed == 0


def test_the_public_api_has_examples():
    from matrix_decompose import decomposition
    attempted = doctest.testmod(decomposition).attempted
    assert attempted > 0
