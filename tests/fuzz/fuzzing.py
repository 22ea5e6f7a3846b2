"""Seeds and case counts for the fuzz suite (see conftest.py)."""

import os


def seed():
    return int(os.environ.get("MATRIX_FUZZ_SEED", "20261214"))


def scaled(count):
    return max(1, int(count * float(os.environ.get("MATRIX_FUZZ_SCALE", "1"))))


FRAGMENTS = ["^", "$", "\\w", "\\d", "\\", ".", "*", "+", "?", "{2,}", "{1,3}", "(", ")", "(?:",
             "|", "[", "]", "[[:alpha:]", "a", "Mat", "::", "<", ">", ".*", "\\$", "'", '"', " ",
             "(\\w+)+", "(a|ab)*", "\u00e9", "\t"]
OPTIONS = ["--offset", "8", "-1", "0x10", "--scalar", "double", "half", "--layout", "row-major",
           "--override-catalog", "--bogus", "--offset=4"]


def registration_line(generator):
    """One random line of a `.matrix-types` file, as bytes: noise, or a register line."""
    kind = generator.randrange(4)
    if kind == 0:
        return bytes(generator.randrange(256) for _ in range(generator.randrange(80)))
    pattern = "".join(generator.choice(FRAGMENTS) for _ in range(generator.randrange(1, 12)))
    words = [generator.choice(OPTIONS) for _ in range(generator.randrange(4))]
    prefix = generator.choice(["register ", "matrix register ", "", "# ", "  register "])
    return (prefix + " ".join([pattern] + words)).encode("utf-8")
