#!/usr/bin/env bash
# Install everything the tests need, then run the whole suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --test
python3 -m pytest tests -q -p no:cacheprovider "$@"
# the LLDB suite again on the newer LLDB that install-deps.sh put beside LLDB 16
lldb23=${MATRIX_LLDB23_VENV:-/opt/lldb23}/bin/lldb
if [ -x "$lldb23" ]; then
    MATRIX_LLDB=$lldb23 python3 -m pytest tests/lldb -q -p no:cacheprovider "$@"
fi
