"""The docstrings' worked examples run as doctests, so they stay true."""

import doctest
import importlib
import os

import pytest

PACKAGE = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "matrix_decompose")
MODULES = sorted(name[:-3] for name in os.listdir(PACKAGE)
                 if name.endswith(".py") and name not in ("__main__.py",))


@pytest.mark.parametrize("name", MODULES)
def test_examples_in_docstrings(name):
    module = importlib.import_module("matrix_decompose" if name == "__init__"
                                     else "matrix_decompose." + name)
    failed, _ = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
    assert failed == 0


def test_the_public_api_has_examples():
    from matrix_decompose import decomposition
    attempted = doctest.testmod(decomposition).attempted
    assert attempted > 0
