"""Talking to GDB as the IDEs do: GDB/MI (the VS Code C/C++ extension).

Small on purpose: enough of the protocol to replay an IDE's requests and
read what its variables view would show.  DAP (GDB 18's ``-i dap``) is
tests/dap_client.py's DapClient, shared with the LLDB tests.
"""

import queue
import subprocess
import threading
import time

from gdb_harness import environment

# ---------------------------------------------------------------- GDB/MI


def parse_mi_value(text, position=0):
    """(value, next position) of an MI value: "c-string", {tuple} or [list]."""
    char = text[position]
    if char == '"':
        return _c_string(text, position)
    closing = "}" if char == "{" else "]"
    position += 1
    items, named = [], char == "{"
    while text[position] != closing:
        if text[position] not in "\"{[":  # name=value
            equals = text.index("=", position)
            name = text[position:equals]
            value, position = parse_mi_value(text, equals + 1)
            items.append((name, value))
            named = named or char == "{"
        else:
            value, position = parse_mi_value(text, position)
            items.append((None, value))
        if text[position] == ",":
            position += 1
    if char == "{":
        return dict(items), position + 1
    return [value if name is None else {name: value} for name, value in items], position + 1


_ESCAPES = {"n": b"\n", "t": b"\t", '"': b'"', "\\": b"\\", "r": b"\r", "e": b"\x1b",
            "a": b"\a", "b": b"\b", "f": b"\f", "v": b"\v"}


def _c_string(text, position):
    out, position = bytearray(), position + 1
    while text[position] != '"':
        char = text[position]
        if char == "\\":
            following = text[position + 1]
            if following in "01234567":
                digits = text[position + 1:position + 4]
                out.append(int(digits, 8))
                position += 4
                continue
            out += _ESCAPES.get(following, following.encode())
            position += 2
            continue
        out += char.encode("utf-8")
        position += 1
    return out.decode("utf-8", "replace"), position + 1


def parse_mi_results(text):
    """name=value,... after a record's class -> dict."""
    return parse_mi_value("{" + text + "}")[0] if text else {}


class MI:
    """gdb --interpreter=mi, one command at a time, with the whole output kept."""

    def __init__(self, gdb, arguments=()):
        self.process = subprocess.Popen([gdb, "--interpreter=mi", "-nx", *arguments],
                                        stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                        stderr=subprocess.STDOUT, env=environment())
        self.lines = queue.Queue()
        self.log = []
        self.token = 0
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for raw in self.process.stdout:
            self.lines.put(raw.decode("utf-8", "replace").rstrip("\r\n"))
        self.lines.put(None)

    def _next(self, deadline):
        line = self.lines.get(timeout=max(0.1, deadline - time.time()))
        if line is None:
            raise EOFError("gdb exited; output so far:\n" + "\n".join(self.log))
        self.log.append(line)
        return line

    def send(self, command, timeout=60):
        """Send ``command``; return (result class, results dict)."""
        self.token += 1
        prefix = str(self.token)
        self.process.stdin.write(("%s%s\n" % (prefix, command)).encode("utf-8"))
        self.process.stdin.flush()
        deadline = time.time() + timeout
        while True:
            line = self._next(deadline)
            if line.startswith(prefix + "^"):
                record = line[len(prefix) + 1:]
                result_class, _, rest = record.partition(",")
                return result_class, parse_mi_results(rest)

    def wait_for(self, record_start, timeout=60):
        """The results of the next async record starting with ``record_start`` (e.g. *stopped)."""
        deadline = time.time() + timeout
        for line in self.log:
            if line.startswith(record_start) and line not in getattr(self, "_seen", ()):
                self._seen = getattr(self, "_seen", set()) | {line}
                return parse_mi_results(line.partition(",")[2])
        while True:
            line = self._next(deadline)
            if line.startswith(record_start):
                self._seen = getattr(self, "_seen", set()) | {line}
                return parse_mi_results(line.partition(",")[2])

    def close(self):
        try:
            self.send("-gdb-exit", timeout=10)
        except Exception:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()

    def console_log(self):
        """The console and log streams (~"..." and &"...") as text."""
        return "".join(parse_mi_value(line, 1)[0] for line in self.log
                       if line[:2] in ('~"', '&"'))

