"""A debug server's connection that dies at a chosen point, the same on every machine:
forward the remote protocol between a debugger and a server, and once the server has sent
``--after`` bytes, SIGKILL the server (and its inferior) and exit, so the debugger loses the
connection mid-scan; with ``--kill inferior``, SIGKILL only the server's inferior (its
children) at that point and go on forwarding, so the process exits mid-scan under a server
that stays.

    python3 cut_connection.py --after BYTES [--kill inferior] -- SERVER ARGS…
        GDB's ``target remote | …``: this process's stdio, and a server it starts on a pipe
    python3 cut_connection.py --after BYTES --listen PORT --connect PORT --server-pid PID
        LLDB's ``gdb-remote PORT``: one connection accepted on 127.0.0.1:PORT, forwarded to
        a server already listening on 127.0.0.1:PORT (its pid: the one to kill)

Killing the server when a progress line appears instead raced the scan: on a fast machine
the scan had finished before the kill."""

import argparse
import os
import selectors
import signal
import socket
import subprocess
import sys


def _children(pid):
    below = []
    for name in os.listdir("/proc"):
        if name.isdigit():
            try:
                with open("/proc/%s/stat" % name, encoding="ascii", errors="replace") as stat:
                    if int(stat.read().rsplit(")", 1)[1].split()[1]) == pid:
                        below.append(int(name))
            except (OSError, IndexError, ValueError):
                pass
    return below


def _kill_all(pids):
    for pid in pids:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def _kill(server_pid):
    _kill_all(_children(server_pid) + [server_pid])


def _inferior_killer(server_pid, kill):
    """With ``kill`` "inferior": what SIGKILLs the server's children (its inferior)."""
    if kill != "inferior":
        return None

    return lambda: _kill_all(_children(server_pid))


def _forward(debugger_in, debugger_out, server_in, server_out, after, at=None):
    """Copy both ways until either side closes or the server has sent ``after`` bytes --
    or, with ``at``, call ``at()`` once then and go on copying until either side closes."""
    selector = selectors.DefaultSelector()
    selector.register(debugger_in, selectors.EVENT_READ, server_in)
    selector.register(server_out, selectors.EVENT_READ, debugger_out)
    sent = 0
    while True:
        for key, _ in selector.select():
            data = os.read(key.fd, 65536)
            if not data:
                return
            if key.fd == server_out:
                sent += len(data)
                if sent >= after:
                    if at is None:
                        return
                    at()
                    at, after = None, float("inf")
            os.write(key.data, data)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--after", type=int, required=True)
    parser.add_argument("--listen", type=int)
    parser.add_argument("--connect", type=int)
    parser.add_argument("--server-pid", type=int)
    parser.add_argument("--kill", choices=("server", "inferior"), default="server")
    parser.add_argument("server", nargs=argparse.REMAINDER)
    arguments = parser.parse_args()
    if arguments.listen is None:
        command = arguments.server[1:] if arguments.server[:1] == ["--"] else arguments.server
        server = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                  bufsize=0)
        _forward(0, 1, server.stdin.fileno(), server.stdout.fileno(), arguments.after,
                 _inferior_killer(server.pid, arguments.kill))
        _kill(server.pid)
        return 0
    listener = socket.socket()
    listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    listener.bind(("127.0.0.1", arguments.listen))
    listener.listen(1)
    debugger, _ = listener.accept()
    server = socket.create_connection(("127.0.0.1", arguments.connect))
    _forward(debugger.fileno(), debugger.fileno(), server.fileno(), server.fileno(),
             arguments.after, _inferior_killer(arguments.server_pid, arguments.kill))
    _kill(arguments.server_pid)
    debugger.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
