"""Put this folder on PYTHONPATH to hide numpy from a debugger's Python (tests of the
pure-Python path of matrix scan)."""

raise ImportError("numpy hidden by tests/shims/no-numpy")
