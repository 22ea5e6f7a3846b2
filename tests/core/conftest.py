"""Makes the repository root and this folder importable for the core's tests."""

import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
for path in (ROOT, HERE):
    if path not in sys.path:
        sys.path.insert(0, path)


def pytest_report_header(config):
    """The seeds of the random tests, so that every failure's run names them."""
    return ["random tests: MATRIX_TEST_SEED=%s (test_scan's base, hypothesis: %s)"
            % (os.environ.get("MATRIX_TEST_SEED", "0"),
               "derandomized" if os.environ.get("MATRIX_TEST_SEED") is None else "seeded")]
