"""A small Debug Adapter Protocol client over stdio, as VS Code talks to a debug adapter.

Framing is ``Content-Length: N\\r\\n\\r\\n{json}``.  A reader thread collects
every message, so a test can wait for a response or an event in any order
(GDB's DAP answers ``launch`` late; lldb-vscode answers it early) and look at
all ``output`` events afterwards.
"""

import json
import queue
import subprocess
import threading
import time


class DapError(AssertionError):
    pass


class DapClient:
    def __init__(self, command, cwd=None, env=None):
        self.process = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                        stderr=subprocess.PIPE, cwd=cwd, env=env)
        self.received = []  # every message, in order
        self._incoming = queue.Queue()
        self._stderr = []
        self._sequence = 0
        threading.Thread(target=self._read, daemon=True).start()
        threading.Thread(target=self._drain_stderr, daemon=True).start()

    def _read(self):
        stream = self.process.stdout
        while True:
            length = None
            while True:
                header = stream.readline()
                if not header:
                    self._incoming.put(None)
                    return
                header = header.strip()
                if not header:
                    break
                name, _, value = header.partition(b":")
                if name.strip().lower() == b"content-length":
                    length = int(value)
            if length is None:
                continue
            message = json.loads(stream.read(length).decode("utf-8"))
            self._incoming.put(message)

    def _drain_stderr(self):
        for line in self.process.stderr:
            self._stderr.append(line.decode("utf-8", "replace"))

    @property
    def stderr(self):
        return "".join(self._stderr)

    def send(self, command, arguments=None):
        """Send a request; return its sequence number without waiting."""
        self._sequence += 1
        message = {"seq": self._sequence, "type": "request", "command": command}
        if arguments is not None:
            message["arguments"] = arguments
        body = json.dumps(message).encode("utf-8")
        self.process.stdin.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
        self.process.stdin.flush()
        return self._sequence

    def _wait(self, matches, what, timeout):
        for message in self.received:
            if matches(message) and not message.get("_taken"):
                message["_taken"] = True
                return message
        deadline = time.monotonic() + timeout
        while True:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise DapError("timed out waiting for %s; received %s; stderr %s" % (
                    what, [m.get("command") or m.get("event") for m in self.received],
                    self.stderr))
            try:
                message = self._incoming.get(timeout=remaining)
            except queue.Empty:
                continue
            if message is None:
                raise DapError("adapter exited waiting for %s; stderr %s" % (what, self.stderr))
            self.received.append(message)
            if matches(message):
                message["_taken"] = True
                return message

    def response(self, sequence, timeout=60):
        """The response to request ``sequence``; raises DapError if it failed."""
        message = self._wait(lambda m: m.get("type") == "response" and
                             m.get("request_seq") == sequence, "response %d" % sequence, timeout)
        if not message.get("success"):
            raise DapError("%s failed: %s" % (message.get("command"), message.get("message")))
        return message.get("body") or {}

    def request(self, command, arguments=None, timeout=60):
        return self.response(self.send(command, arguments), timeout)

    def event(self, name, timeout=60):
        return self._wait(lambda m: m.get("type") == "event" and m.get("event") == name,
                          "event %s" % name, timeout).get("body") or {}

    def events(self, name):
        """Every ``name`` event received so far."""
        while True:
            try:
                message = self._incoming.get_nowait()
            except queue.Empty:
                break
            if message is not None:
                self.received.append(message)
        return [m.get("body") or {} for m in self.received
                if m.get("type") == "event" and m.get("event") == name]

    def output(self):
        """The text of every ``output`` event received so far, joined."""
        return "".join(body.get("output", "") for body in self.events("output"))

    def close(self):
        try:
            self.send("disconnect", {"terminateDebuggee": True})
            self.process.wait(timeout=10)
        except Exception:
            pass
        if self.process.poll() is None:
            self.process.kill()
            self.process.wait()
