"""Request guards of the annotation tool (docs/annotate.md "Security model").

The server runs on a person's machine and can write annotation files, so:
- Host must be one of the server's own names (host:port). A page on another site that points its
  own name at 127.0.0.1 (DNS rebinding) sends its own name as Host and is refused.
- Origin, when a browser sends one (every fetch / form POST does), must be the server's own origin,
  so no other site's page can post a save (CSRF); a state-changing request whose Sec-Fetch-Site
  says it came from another site is refused even without Origin.
- Request bodies are limited (Content-Length checked up front, streamed bytes counted too).
- Responses carry a strict Content-Security-Policy and no-sniff / no-frame headers.
Requests from non-browser clients (no Origin, no Sec-Fetch-Site) with a right Host are allowed:
only the machine's own users can reach a 127.0.0.1 server.
"""

from __future__ import annotations

from starlette.datastructures import Headers
from starlette.responses import PlainTextResponse
from starlette.types import ASGIApp, Message, Receive, Scope, Send

LOCAL_NAMES = ("127.0.0.1", "localhost", "[::1]")
SAFE_METHODS = ("GET", "HEAD")
HEADERS = [
    (b"content-security-policy", b"default-src 'self'; img-src 'self' data: blob:; style-src 'self'; "
                                 b"script-src 'self'; connect-src 'self'; frame-ancestors 'none'; "
                                 b"base-uri 'none'; form-action 'none'"),
    (b"x-content-type-options", b"nosniff"),
    (b"x-frame-options", b"DENY"),
    (b"referrer-policy", b"no-referrer"),
    (b"cache-control", b"no-store"),
]


def allowed_hosts(host: str, port: int, extra: tuple = ()) -> frozenset[str]:
    """host:port names this server answers to: the bound address, the loopback names, and `extra`."""
    bound = f"[{host}]" if ":" in host and not host.startswith("[") else host
    names = {bound, *LOCAL_NAMES, *extra} if host not in ("0.0.0.0", "[::]", "::") else {*LOCAL_NAMES, *extra}
    return frozenset(f"{n}:{port}" for n in names)


class Guard:
    """ASGI middleware enforcing the rules above before the app sees a request."""

    def __init__(self, app: ASGIApp, hosts: frozenset[str], max_body: int):
        self.app = app
        self.hosts = hosts
        self.origins = frozenset(f"http://{h}" for h in hosts)
        self.max_body = max_body

    def refusal(self, scope: Scope) -> PlainTextResponse | None:
        h = Headers(scope=scope)
        host = h.get("host", "")
        if host.lower() not in self.hosts:
            return PlainTextResponse(f"refused: Host {host!r} is not this server's "
                                     f"(expected one of {sorted(self.hosts)}; DNS rebinding guard)", 403)
        origin = h.get("origin")
        if origin is not None and origin.lower() not in self.origins:
            return PlainTextResponse(f"refused: Origin {origin!r} is not this server's (cross-site request)", 403)
        if scope["method"] not in SAFE_METHODS:
            site = h.get("sec-fetch-site")
            if site is not None and site not in ("same-origin", "none"):
                return PlainTextResponse(f"refused: a {site} request may not change anything", 403)
            if h.get("content-type", "").split(";")[0].strip().lower() != "application/json":
                return PlainTextResponse("refused: requests that change something must be application/json", 415)
        length = h.get("content-length")
        if length is not None and (not length.isdigit() or int(length) > self.max_body):
            return PlainTextResponse(f"refused: body of {length} bytes is over the limit of {self.max_body}", 413)
        return None

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        refused = self.refusal(scope)
        if refused is not None:
            await refused(scope, receive, send)
            return
        chunks, size, more = [], 0, True
        while more:
            # Read the whole (limited) body first: chunked bodies carry no Content-Length.
            message = await receive()
            if message["type"] != "http.request":
                return                                   # the client went away
            chunks.append(message.get("body", b""))
            size += len(chunks[-1])
            more = message.get("more_body", False)
            if size > self.max_body:
                await PlainTextResponse(f"refused: body is over the limit of {self.max_body} bytes", 413)(
                    scope, receive, send)
                return
        body, replayed = b"".join(chunks), False

        async def buffered_receive() -> Message:
            nonlocal replayed
            if not replayed:
                replayed = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        async def send_with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                message = {**message, "headers": list(message.get("headers", [])) + HEADERS}
            await send(message)

        await self.app(scope, buffered_receive, send_with_headers)
