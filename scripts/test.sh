#!/usr/bin/env bash
# Install everything the tests need, then run the whole suite (-rs: every skip with its reason).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --test
# every debugger the README lists as tested must be here: a missing one fails, never skips
gdb18=${MATRIX_GDB18_VENV:-/opt/gdb18}/bin/gdb
lldb23=${MATRIX_LLDB23_VENV:-/opt/lldb23}/bin/lldb
for debugger in gdb "$gdb18" lldb-16 lldb-vscode-16 "$lldb23" /usr/bin/rustc /usr/bin/cargo \
                /usr/bin/rust-gdb; do
    command -v "$debugger" >/dev/null || { echo "test.sh: $debugger is missing" >&2; exit 1; }
done
rust_lldb=${MATRIX_RUST_LLDB:-/opt/rust-lldb}/usr/lib/rustlib/etc/lldb_lookup.py
[ -f "$rust_lldb" ] || { echo "test.sh: $rust_lldb (Rust's LLDB formatters) is missing" >&2; exit 1; }
# the linter and the type checker, configured in pyproject.toml
python3 -m ruff check .
python3 -m mypy
python3 -m pytest tests -q -p no:cacheprovider -rs "$@"
# the LLDB suite again on the newer LLDB that install-deps.sh put beside LLDB 16
MATRIX_LLDB=$lldb23 python3 -m pytest tests/lldb -q -p no:cacheprovider -rs "$@"
