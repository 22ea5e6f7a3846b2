"""Seeds and case counts for the fuzz suite (see conftest.py)."""

import os


def seed():
    return int(os.environ.get("MATRIX_FUZZ_SEED", "20261214"))


def scaled(count):
    return max(1, int(count * float(os.environ.get("MATRIX_FUZZ_SCALE", "1"))))
