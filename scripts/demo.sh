#!/usr/bin/env bash
# The main job in one command: install what is needed, build the demo scene,
# and print its matrices the way GDB and LLDB show them with the printers loaded.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
bash scripts/install-deps.sh
build=${TMPDIR:-/tmp}/matrix-printers-demo
mkdir -p "$build"
g++ -g -O0 -std=c++17 -I/usr/include/eigen3 -o "$build/scene" examples/scene.cpp

values=(camera.view camera.projection d3d_world d3d_projection "nodes[0].local" "nodes[1].local"
        "nodes[2].local" "nodes[3].local" sheared rig bone vertex_colors corrupted)

echo "== the command line: python3 -m matrix_decompose (pasted from a debugger)"
echo "\$ python3 -m matrix_decompose '{{2, 0, 0, 0}, {0, 3, 0, 0}, {0, 0, 4, 0}, {1, 2, 3, 1}}'"
python3 -m matrix_decompose '{{2, 0, 0, 0}, {0, 3, 0, 0}, {0, 0, 4, 0}, {1, 2, 3, 1}}'

echo
echo "== GDB $(gdb --version | head -1 | sed 's/.* //')"
gdb_args=(-nx -batch -iex "source $root/gdb_printers/load.py" -ex "break render" -ex run -ex up)
for value in "${values[@]}"; do gdb_args+=(-ex "echo print $value\\n" -ex "print $value"); done
gdb_args+=(-ex "echo print/r raw   (GDB's own output, for contrast)\\n" -ex "print/r raw"
           -ex "echo print raw\\n" -ex "print raw"
           -ex "echo matrix d3d_projection --depth d3d\\n" -ex "matrix d3d_projection --depth d3d")
gdb "${gdb_args[@]}" "$build/scene" 2>&1 | grep -v -e '^Breakpoint' -e '^\[' -e '^Using host' \
    -e '^#' -e '^[0-9]\+\s' -e '^rendering'

echo
echo "== LLDB $(lldb-16 --version | head -1 | sed 's/lldb version //')"
lldb_args=(-b -o "command script import $root/lldb_formatters" -o "breakpoint set -n render"
           -o "settings set stop-line-count-before 0" -o "settings set stop-line-count-after 0"
           -o run -o "frame select 1")
for value in "${values[@]}"; do lldb_args+=(-o "frame variable $value"); done
lldb_args+=(-o "frame variable raw" -o "frame variable --raw raw")
# keep the frame variable commands and what they print (of LLDB's raw glm, the first lines)
lldb-16 "${lldb_args[@]}" "$build/scene" 2>&1 | awk '
    /^\(lldb\) frame variable/ { shown = 1; lines = 0; raw = /--raw/; print; next }
    /^\(lldb\)/ { shown = 0; next }
    shown && (!raw || ++lines <= 12) { print }
    shown && raw && lines == 13 { print "  ... (and so on, for all sixteen numbers)" }'
