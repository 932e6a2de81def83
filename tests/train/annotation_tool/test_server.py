"""The API over real HTTP (uvicorn on 127.0.0.1): photos by id only, Host / Origin guards, size limits."""

import http.client
import json
import urllib.request

import pytest

from tests.helpers.annotation_photos import H, W, weak_annotation, write_json, write_photos
from train.annotation_tool.security import allowed_hosts
from train.annotation_tool.server import Running
from train.annotation_tool.store import PhotoStore
from train.evaluation import annotations as ann

POLY = [[10, 15], [49, 15], [49, 74], [10, 74]]


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    root = tmp_path_factory.mktemp("served")
    write_photos(root / "photos", 2)
    (root / "secret.txt").write_text("do not serve")
    write_json(root / "weak" / "p1.json", weak_annotation("p1.png"))
    with Running(PhotoStore(root / "photos", root / "ann", root / "weak"), max_body=200_000) as s:
        yield s, root


def request(server, method, path, body=None, headers=None):
    s, _ = server
    c = http.client.HTTPConnection("127.0.0.1", s.port, timeout=30)
    h = {"Host": f"127.0.0.1:{s.port}", **(headers or {})}
    data = None
    if body is not None:
        data = body if isinstance(body, bytes) else json.dumps(body).encode()
        h.setdefault("Content-Type", "application/json")
    c.request(method, path, body=data, headers=h)     # the path goes out as written, no normalising
    r = c.getresponse()
    out = r.status, r.read(), dict(r.getheaders())
    c.close()
    return out


def test_listing_image_and_page(server):
    status, body, headers = request(server, "GET", "/api/photos")
    assert status == 200 and [p["id"] for p in json.loads(body)["photos"]] == ["p0", "p1"]
    assert "default-src 'self'" in headers["content-security-policy"] and headers["x-frame-options"] == "DENY"
    status, body, headers = request(server, "GET", "/api/photos/p0/image")
    assert status == 200 and headers["content-type"] == "image/png" and body[:8] == b"\x89PNG\r\n\x1a\n"
    status, body, _ = request(server, "GET", "/")
    assert status == 200 and b'<script type="module" src="/static/app.js">' in body
    for name in ("app.js", "view.js", "tools.js", "keys.js", "api.js", "style.css"):
        assert request(server, "GET", f"/static/{name}")[0] == 200, name


@pytest.mark.parametrize("path", [
    "/api/photos/../../secret.txt/image", "/api/photos/..%2F..%2Fsecret.txt/image",
    "/api/photos/%2Fetc%2Fpasswd/image", "/api/photos/%2e%2e%2fsecret/image", "/api/photos/p0.png/image",
    "/static/../../secret.txt", "/static/..%2F..%2F..%2Fsecret.txt", "/static/%2Fetc%2Fpasswd",
    "/api/photos/secret/annotation", "/../secret.txt",
])
def test_paths_from_the_client_never_reach_a_file(server, path):
    status, body, _ = request(server, "GET", path)
    assert status == 404, (path, status, body[:200])
    assert b"do not serve" not in body and b"root:" not in body


@pytest.mark.parametrize("headers, why", [
    ({"Host": "evil.example:80"}, b"DNS rebinding"),
    ({"Origin": "http://evil.example"}, b"Origin 'http://evil.example' is not this server's"),
    ({"Origin": "null"}, b"is not this server's"),
    ({"Sec-Fetch-Site": "cross-site"}, b"cross-site request may not change anything"),
    ({"Content-Type": "text/plain"}, b"must be application/json"),
])
def test_foreign_requests_are_refused(server, headers, why):
    s, root = server
    status, body, _ = request(server, "POST", "/api/photos/p0/save",
                              {"base": None, "ops": [{"op": "polygon", "id": 1, "points": POLY}],
                               "status": "done", "version": None}, headers)
    assert status in (403, 415) and why in body
    assert not (root / "ann" / "p0.json").exists()


def test_a_foreign_host_cannot_even_read(server):
    status, body, _ = request(server, "GET", "/api/photos/p0/image", headers={"Host": "attacker.test"})
    assert status == 403 and b"PNG" not in body


def test_the_servers_own_origin_may_save(server):
    s, root = server
    status, body, _ = request(server, "POST", "/api/photos/p0/save",
                              {"base": None, "ops": [{"op": "polygon", "id": 1, "points": POLY}],
                               "status": "done", "version": None},
                              {"Origin": f"http://localhost:{s.port}", "Sec-Fetch-Site": "same-origin"})
    assert status == 200, body
    d = json.loads((root / "ann" / "p0.json").read_text())
    ann.validate(d)
    assert d["source"] == "human" and json.loads(body)["counts"]["n_regions"] == 1


def test_bodies_over_the_limit_are_refused(server):
    big = {"base": None, "ops": [{"op": "scribble", "width": 2, "points": [[1, 1]] * 40000}]}
    status, body, _ = request(server, "POST", "/api/photos/p0/derive", big)
    assert status == 413 and b"over the limit" in body
    # Without Content-Length (chunked), the streamed bytes are counted.
    s, _ = server
    c = http.client.HTTPConnection("127.0.0.1", s.port, timeout=30)
    c.putrequest("POST", "/api/photos/p0/derive", skip_host=True)
    for k, v in {"Host": f"127.0.0.1:{s.port}", "Content-Type": "application/json",
                 "Transfer-Encoding": "chunked"}.items():
        c.putheader(k, v)
    c.endheaders()
    chunk = b"x" * 100_000
    for _ in range(3):
        c.send(b"%x\r\n%s\r\n" % (len(chunk), chunk))
    c.send(b"0\r\n\r\n")
    r = c.getresponse()
    assert r.status == 413
    c.close()


def test_bad_input_gets_one_clear_error(server):
    status, body, _ = request(server, "POST", "/api/photos/p0/derive", b"{nope")
    assert status == 422 and b"request body: not JSON" in body
    status, body, _ = request(server, "POST", "/api/photos/p0/derive",
                              {"base": None, "ops": [{"op": "polygon", "id": 1, "points": [[1, 1]]}]})
    assert status == 422 and json.loads(body)["error"].startswith("edit 0 (polygon): field 'points'")
    wrong = ann.to_dict(ann.Annotation(10, 10, "human"))
    status, body, _ = request(server, "POST", "/api/photos/p0/derive", {"base": wrong, "ops": []})
    assert status == 422 and b"the photo is 90x120" in body


def test_derive_returns_the_metrics_masks(server):
    status, body, _ = request(server, "GET", "/api/photos/p1/annotation")
    got = json.loads(body)
    assert got["origin"] == "start-from" and (got["height"], got["width"]) == (H, W)
    status, body, _ = request(server, "POST", "/api/photos/p1/derive", {"base": got["base"], "ops": [], "canny": True})
    r = json.loads(body)
    from tests.helpers.annotation_photos import photo
    m = ann.masks(ann.from_dict(got["base"]), photo(1))
    assert r["counts"]["e_r"] == m.e_r.sum() and r["counts"]["e_s"] == m.e_s.sum()
    assert ann.rle_decode({"size": [H, W], "counts": r["e_canny"]}).sum() == m.e_canny.sum()


def test_a_wildcard_address_prints_a_url_its_guard_accepts(tmp_path):
    write_photos(tmp_path / "photos", 1)
    with Running(PhotoStore(tmp_path / "photos"), host="0.0.0.0") as s:
        assert s.url.startswith("http://127.0.0.1:")
        with urllib.request.urlopen(s.url + "/api/photos", timeout=30) as r:
            assert r.status == 200


def test_allowed_hosts():
    assert allowed_hosts("127.0.0.1", 8) == {"127.0.0.1:8", "localhost:8", "[::1]:8"}
    assert "box.lan:8" in allowed_hosts("0.0.0.0", 8, ("box.lan",)) and "0.0.0.0:8" not in allowed_hosts("0.0.0.0", 8)
