"""Start the web app in a subprocess on a free localhost port (for the UI tests)."""

from __future__ import annotations

import os
import socket
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
SRC = HERE.parents[1] / "src"


#: Upload limit of the test server (bytes): small, so an oversized upload is cheap to make.
UPLOAD_LIMIT = 200_000


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass
class Server:
    proc: subprocess.Popen
    url: str
    stdout: list[str] = field(default_factory=list)
    stderr: list[str] = field(default_factory=list)

    def get(self, path: str, *, headers: dict | None = None, data: bytes | None = None,
            method: str | None = None, timeout: float = 30.0):  # fmt: skip
        """(status, body text, response headers) of one request (no redirects followed)."""
        base = self.url.split("?")[0].rstrip("/")
        req = urllib.request.Request(base + path, data=data, headers=headers or {}, method=method)
        opener = urllib.request.build_opener(_NoRedirect)
        try:
            with opener.open(req, timeout=timeout) as r:
                return r.status, r.read().decode("utf-8", "replace"), dict(r.headers)
        except urllib.error.HTTPError as e:
            return e.code, e.read().decode("utf-8", "replace"), dict(e.headers)

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(timeout=5)


class _NoRedirect(urllib.request.HTTPRedirectHandler):
    def redirect_request(self, *args, **kwargs):
        return None


def _env() -> dict[str, str]:
    env = {
        k: v for k, v in os.environ.items() if not k.startswith(("PYTEST_", "NICEGUI_"))
    }  # NiceGUI's pytest mode otherwise
    env["PYTHONPATH"] = os.pathsep.join([str(SRC), str(HERE), env.get("PYTHONPATH", "")])
    env.setdefault("OPENBLAS_NUM_THREADS", "1")
    env["UPSETLAB_UI_WORKERS"] = "2"
    return env


def start(args: list[str], *, timeout: float = 90.0) -> Server:
    """Run ``python ARGS...`` and wait for its ``upsetlab ui: serving URL`` line."""
    proc = subprocess.Popen([sys.executable, *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=_env(), cwd=HERE)  # fmt: skip
    srv = Server(proc, "")
    ready = threading.Event()

    def read(stream, lines):
        for line in stream:
            lines.append(line.rstrip("\n"))
            if "upsetlab ui: serving " in line:
                srv.url = line.split("serving ", 1)[1].strip()
                ready.set()

    threading.Thread(target=read, args=(proc.stdout, srv.stdout), daemon=True).start()
    threading.Thread(target=read, args=(proc.stderr, srv.stderr), daemon=True).start()
    t0 = time.monotonic()
    while not ready.wait(0.2):
        if proc.poll() is not None or time.monotonic() - t0 > timeout:
            srv.stop()
            raise RuntimeError("the UI server did not start:\n" + "\n".join(srv.stderr[-30:]))
    return srv


def start_app(db: Path, *, upload_limit: int = UPLOAD_LIMIT, extra=("ui_testapp",)) -> Server:
    """The app with the test pages, a store at ``db`` and a small upload limit."""
    code = ("import sys; from upsetlab.ui.app import run; "
            f"run(port={free_port()}, db_url={f'sqlite:///{db}'!r}, "
            f"upload_limit={upload_limit}, extra_pages={list(extra)!r})")  # fmt: skip
    return start(["-c", code])


def displayed(page, testid: str) -> str:
    """The text the element ``testid`` shows: for a select, its displayed value. NiceGUI 4's
    Quasar puts a select's attributes on its focus-target ``<input>`` (the value is that
    input's), NiceGUI 3's on the wrapper (the value is its text)."""
    el = page.get_by_test_id(testid)
    if el.evaluate("e => e.tagName") == "INPUT":
        return el.input_value()
    return el.inner_text()


def goto(page, url: str) -> None:
    """Open ``url`` and wait for NiceGUI's websocket handshake (events sent before it, such as
    typing into a field right after the load, would be lost)."""
    page.goto(url)
    page.wait_for_function("window.did_handshake === true", timeout=30000)
