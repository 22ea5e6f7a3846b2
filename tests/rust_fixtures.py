"""The Rust fixtures (tests/fixtures/rust_*): built offline by Debian's rustc and cargo against
Debian's crates, and Rust's own debugger printers beside ours.

Debian's tools by their paths, never the first rustc on PATH: a rustup toolchain there
(~/.cargo/bin) is not what CI has, and its printers differ.  The crate's
``.cargo/config.toml`` points cargo at /usr/share/cargo/registry (the ``librust-*-dev``
packages); a private CARGO_HOME keeps a user's cargo configuration out.  Rust's GDB printers
come with Debian's ``rust-gdb`` (run with RUST_GDB naming the GDB); Rust's LLDB formatters
are Debian's ``rust-lldb`` files, which scripts/install-deps.sh unpacks into /opt/rust-lldb
(the package needs python3-lldb-14, which python3-lldb-16 excludes) and which are loaded as
the ``rust-lldb`` wrapper loads them: ``lldb_lookup.py`` imported, ``lldb_commands`` sourced.
"""

import glob
import hashlib
import os
import re
import shutil
import subprocess

import pytest

import support

RUSTC = "/usr/bin/rustc"
CARGO = "/usr/bin/cargo"
RUST_GDB = "/usr/bin/rust-gdb"
REGISTRY = "/usr/share/cargo/registry"
# Debian's rust-lldb files: installed (/usr), or unpacked where install-deps.sh puts them
RUST_LLDB_ETC = tuple(os.path.join(root, "lib", "rustlib", "etc") for root in (
    os.path.join(os.environ.get("MATRIX_RUST_LLDB", "/opt/rust-lldb"), "usr"), "/usr"))
INSTALL = "apt-get install rustc cargo librust-euclid-dev"
BUILD_TIMEOUT = 900
_CRATE_FILES = ("Cargo.toml", os.path.join(".cargo", "config.toml"))


def missing(crate="euclid-0.20"):
    """Why the Rust fixtures cannot be built here (None when they can)."""
    absent = [tool for tool in (RUSTC, CARGO) if not os.access(tool, os.X_OK)]
    if not glob.glob(os.path.join(REGISTRY, crate + "*", "Cargo.toml")):
        absent.append("the crate %s in %s" % (crate, REGISTRY))
    if absent:
        return "Debian's %s not installed (%s)" % (", ".join(absent), INSTALL)
    return None


def program_or_skip(crate="rust_euclid"):
    """The built crate, or the test skipped with the packages to install."""
    absent = missing()
    if absent:
        pytest.skip(absent)
    return build(crate)


def rust_lldb_etc():
    """The directory of Rust's LLDB formatters (lldb_lookup.py, lldb_commands), or None."""
    for directory in RUST_LLDB_ETC:
        if all(os.path.exists(os.path.join(directory, name))
               for name in ("lldb_lookup.py", "lldb_commands", "rust_types.py")):
            return directory
    return None


def rust_lldb_commands(directory):
    """The LLDB commands that load Rust's formatters, as the ``rust-lldb`` wrapper passes them
    (its --one-line-before-file and --source-before-file)."""
    return ['command script import "%s"' % os.path.join(directory, "lldb_lookup.py"),
            "command source -s 1 %s" % os.path.join(directory, "lldb_commands")]


def _sources(crate):
    root = os.path.join(support.FIXTURES, crate)
    names = list(_CRATE_FILES) + sorted(os.path.relpath(path, root) for path in
                                        glob.glob(os.path.join(root, "src", "*.rs")))
    return root, names


def build(crate="rust_euclid"):
    """The debug build of tests/fixtures/CRATE (cached by its sources and rustc's version)."""
    root, names = _sources(crate)
    digest = hashlib.sha1(rustc_version().encode())
    for name in names:
        with open(os.path.join(root, name), "rb") as handle:
            digest.update(name.encode() + b"\0" + handle.read())
    directory = os.path.join(support.BUILD, "%s-%s" % (crate, digest.hexdigest()[:12]))
    program = os.path.join(directory, "target", "debug", crate)
    if os.path.exists(program):
        return program
    tree = os.path.join(directory, "crate")
    shutil.rmtree(tree, ignore_errors=True)
    for name in names:  # a copy: cargo writes Cargo.lock beside Cargo.toml
        os.makedirs(os.path.dirname(os.path.join(tree, name)), exist_ok=True)
        shutil.copy(os.path.join(root, name), os.path.join(tree, name))
    env = dict(os.environ, RUSTC=RUSTC, CARGO_HOME=os.path.join(directory, "cargo-home"),
               CARGO_TARGET_DIR=os.path.join(directory, "target"),
               PATH="/usr/bin:/bin")  # Debian's linker and tools, not a rustup toolchain's
    built = subprocess.run([CARGO, "build", "--offline", "--jobs", "1"], cwd=tree, env=env,
                           capture_output=True, text=True, timeout=BUILD_TIMEOUT)
    if built.returncode != 0:
        raise RuntimeError("cargo build of %s failed:\n%s" % (crate, built.stderr[-4000:]))
    return program


def rustc_version():
    return subprocess.run([RUSTC, "--version"], capture_output=True, text=True,
                          timeout=60).stdout.strip()


def expectations(crate="rust_euclid"):
    """[(name, summary)] from the crate's "// expect: NAME => TEXT" lines, as a C++ fixture's."""
    return support.expectations(os.path.join(crate, "src", "main.rs"))


_IMAGE = re.compile(r"^image (\w+) (.*) -> (.*)$")
_NORM = re.compile(r"^norm (\w+) (\S+)$")


def oracle(program):
    """What euclid's own functions say, as ``PROGRAM --images`` prints it:
    ({name: [(point, image)]}, {quaternion's name: its norm})."""
    finished = subprocess.run([program, "--images"], capture_output=True, text=True,
                              timeout=60, check=True)
    images, norms = {}, {}
    for line in finished.stdout.splitlines():
        match, norm = _IMAGE.match(line), _NORM.match(line)
        if match:
            point, image = ([float(word) for word in part.split()] for part in match.groups()[1:])
            images.setdefault(match.group(1), []).append((point, image))
        elif norm:
            norms[norm.group(1)] = float(norm.group(2))
    return images, norms
