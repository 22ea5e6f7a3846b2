"""The docstrings' worked examples run as doctests, so they stay true.

A module joins the run only when its source has an example (``>>>``), and then doctest
must find and run at least one: an example doctest cannot see (in a comment, a private
helper's string that is not a docstring) would otherwise pass as "0 failed of 0"."""

import doctest
import importlib
import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGES = ("matrix_decompose", "debugger_common", "matrix_install")
# the public API's modules: each must keep worked examples
DOCUMENTED = ("matrix_decompose.decomposition", "matrix_decompose.euler",
              "matrix_decompose.formatting", "matrix_decompose.quaternion")


def _modules():
    for package in PACKAGES:
        folder = os.path.join(ROOT, package)
        for directory, _, files in os.walk(folder):
            for name in files:
                if not name.endswith(".py") or name == "__main__.py":
                    continue
                path = os.path.join(directory, name)
                parts = os.path.relpath(path, ROOT)[:-3].split(os.sep)
                if parts[-1] == "__init__":
                    parts.pop()
                with open(path, encoding="utf-8") as source:
                    if ">>>" in source.read():
                        yield ".".join(parts)


MODULES = sorted(_modules())


@pytest.mark.parametrize("name", MODULES)
def test_examples_in_docstrings(name):
    module = importlib.import_module(name)
    failed, attempted = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
    assert attempted > 0, "%s has '>>>' but doctest runs none of its examples" % name
    assert failed == 0


@pytest.mark.parametrize("name", DOCUMENTED)
def test_the_public_api_has_examples(name):
    assert name in MODULES, "%s has no worked example" % name
