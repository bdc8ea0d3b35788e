"""The server's guard (a plain ASGI middleware, outermost): token, parameters, body size.

* **Token**: when the server has one (required for a non-local bind), every HTTP request and
  websocket needs it: ``?token=T`` once (answered by a redirect that sets an HttpOnly,
  SameSite=Strict cookie and drops the token from the address), the cookie afterwards, or an
  ``X-Upsetlab-Token`` / ``Authorization: Bearer T`` header. Otherwise 401 (websocket: closed).
  Compared in constant time.
* **Parameters**: a query parameter (name or value) or a URL path segment that looks like a
  file path (``..``, a separator in a value, ``~``, NUL, a drive letter) is refused with 400
  before any page runs. Pages take model names and ids only, and check them again
  (:meth:`upsetlab.ui.context.UiContext.param`).
* **Host** (local binds without a token): a request whose ``Host`` header is not the loopback
  address or ``localhost`` is refused with 421, so a web page elsewhere cannot reach the
  server through a domain that resolves to 127.0.0.1 (DNS rebinding).
* **Body size**: a request body larger than the upload limit (plus 64 KiB of multipart
  framing) is refused with 413, by its ``Content-Length`` or, when chunked, as soon as the
  bytes received pass the limit.
"""

from __future__ import annotations

import hmac
import ipaddress
from collections.abc import Awaitable, Callable
from http.cookies import SimpleCookie
from typing import Any
from urllib.parse import parse_qsl, urlencode

from upsetlab.ui.context import looks_like_path

COOKIE = "upsetlab_token"
#: Multipart boundaries and headers around an uploaded file.
FRAMING = 64 * 1024

Scope = dict[str, Any]
ASGIApp = Callable[..., Awaitable[None]]


class Guard:
    """ASGI middleware; ``Guard(app, token=..., max_body=...)``."""

    def __init__(self, app: ASGIApp, token: str | None = None, max_body: int = 5 << 20,
                 local_only: bool = False) -> None:  # fmt: skip
        self.app = app
        self.token = token or None
        self.max_body = int(max_body) + FRAMING
        self.local_only = bool(local_only) and self.token is None

    async def __call__(self, scope: Scope, receive: Callable, send: Callable) -> None:
        kind = scope.get("type")
        if kind not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        query = parse_qsl(scope.get("query_string", b"").decode("latin-1"), keep_blank_values=True)
        if self.local_only and not _local_host(_header(scope, b"host")):
            await self._refuse(
                kind,
                send,
                receive,
                421,
                "refused: this server answers only to localhost / 127.0.0.1",
            )
            return
        bad = self._bad_parameter(scope, query)
        if bad:
            await self._refuse(kind, send, receive, 400, f"refused: {bad}")
            return
        if self.token is not None:
            given = dict(query).get("token")
            if given is not None and kind == "http" and _same(given, self.token):
                await self._redirect_with_cookie(scope, query, send)
                return
            if not self._authorized(scope, given):
                await self._refuse(kind, send, receive, 401,
                                   "unauthorized: open the address printed by `upsetlab ui` "
                                   "(it carries ?token=...)")  # fmt: skip
                return
        if kind == "http":
            length = _header(scope, b"content-length")
            if length is not None and length.strip().isdigit():
                if int(length) > self.max_body:
                    await self._refuse(kind, send, receive, 413, self._too_large())
                    return
                receive = self._capped(receive)
            elif scope.get("method", "GET") not in ("GET", "HEAD", "OPTIONS"):
                # no length given (chunked): read the body here, up to the limit, then replay it
                chunks, size = [], 0
                while True:
                    message = await receive()
                    if message["type"] != "http.request":
                        return
                    chunks.append(message.get("body", b""))
                    size += len(chunks[-1])
                    if size > self.max_body:
                        await _plain(send, 413, self._too_large())
                        return
                    if not message.get("more_body", False):
                        break
                receive = _replay(b"".join(chunks), receive)
        await self.app(scope, receive, send)

    # -- checks -----------------------------------------------------------------------------
    def _too_large(self) -> str:
        return f"refused: the upload is larger than the limit of {self.max_body - FRAMING} bytes"

    @staticmethod
    def _bad_parameter(scope: Scope, query: list[tuple[str, str]]) -> str | None:
        raw_path = scope.get("raw_path") or scope.get("path", "").encode()
        path = raw_path.decode("latin-1")
        segments = path.replace("%2e", ".").replace("%2E", ".").replace("%2f", "/").split("/")
        if any(
            s in ("..", ".") or "\\" in s or "%5c" in s.lower() or "\x00" in s for s in segments
        ):
            return f"the address {path!r} is not a plain path"
        for name, value in query:
            if looks_like_path(name):
                return f"parameter name {name!r} looks like a file path"
            if looks_like_path(value):
                return f"parameter {name}={value!r} looks like a file path"
        return None

    def _authorized(self, scope: Scope, given: str | None) -> bool:
        assert self.token is not None
        if given is not None and _same(given, self.token):
            return True
        header = _header(scope, b"x-upsetlab-token")
        if header is not None and _same(header, self.token):
            return True
        auth = _header(scope, b"authorization")
        if auth is not None and auth.lower().startswith("bearer ") and _same(auth[7:], self.token):
            return True
        cookie = _header(scope, b"cookie")
        if cookie:
            jar = SimpleCookie()
            try:
                jar.load(cookie)
            except Exception:  # noqa: BLE001 - a malformed cookie is no token
                return False
            if COOKIE in jar and _same(jar[COOKIE].value, self.token):
                return True
        return False

    def _capped(self, receive: Callable) -> Callable:
        """A body that sends more than its Content-Length allows ends as a disconnect."""
        seen = 0
        limit = self.max_body

        async def capped() -> dict:
            nonlocal seen
            message = await receive()
            if message.get("type") == "http.request":
                seen += len(message.get("body", b""))
                if seen > limit:
                    return {"type": "http.disconnect"}
            return message

        return capped

    # -- answers ----------------------------------------------------------------------------
    async def _redirect_with_cookie(self, scope: Scope, query: list, send: Callable) -> None:
        rest = urlencode([(k, v) for k, v in query if k != "token"])
        location = (scope.get("root_path", "") + scope.get("path", "/")) + (
            f"?{rest}" if rest else ""
        )
        cookie = f"{COOKIE}={self.token}; HttpOnly; SameSite=Strict; Path=/"
        await send({"type": "http.response.start", "status": 303,
                    "headers": [(b"location", location.encode("latin-1")),
                                (b"set-cookie", cookie.encode("latin-1")),
                                (b"content-length", b"0")]})  # fmt: skip
        await send({"type": "http.response.body", "body": b""})

    @staticmethod
    async def _refuse(kind: str, send: Callable, receive: Callable, status: int, text: str) -> None:
        if kind == "websocket":
            message = await receive()
            if message.get("type") == "websocket.connect":
                await send({"type": "websocket.close", "code": 4000 + status})
            return
        await _plain(send, status, text)


async def _plain(send: Callable, status: int, text: str) -> None:
    body = (text + "\n").encode("utf-8")
    await send({"type": "http.response.start", "status": status,
                "headers": [(b"content-type", b"text/plain; charset=utf-8"),
                            (b"content-length", str(len(body)).encode())]})  # fmt: skip
    await send({"type": "http.response.body", "body": body})


def _replay(body: bytes, receive: Callable) -> Callable:
    sent = False

    async def replay() -> dict:
        nonlocal sent
        if not sent:
            sent = True
            return {"type": "http.request", "body": body, "more_body": False}
        return await receive()

    return replay


def is_local(host: str) -> bool:
    """True for loopback addresses and ``localhost`` (nothing else can reach the server)."""
    if host.strip().lower() in ("localhost", "localhost.localdomain"):
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def _local_host(host: str | None) -> bool:
    if not host:
        return False
    name = host.rsplit(":", 1)[0] if not host.endswith("]") else host
    return name.strip("[]").lower() in ("127.0.0.1", "localhost", "::1") or name.startswith("127.")


def _header(scope: Scope, name: bytes) -> str | None:
    for k, v in scope.get("headers", []):
        if k.lower() == name:
            return v.decode("latin-1")
    return None


def _same(a: str, b: str) -> bool:
    return hmac.compare_digest(a.encode("utf-8", "replace"), b.encode("utf-8", "replace"))


__all__ = ["COOKIE", "Guard", "is_local"]
