"""Autosaved drafts over real HTTP: written only over the draft the page expects (two pages cannot
replace each other's), validated like edits, removed by the owner's save, behind the same guards
as saves; and the raw pixels the page draws."""

import http.client
import json

import numpy as np
import pytest

from tests.helpers.annotation_photos import H, W, photo, write_photos
from train.annotation_tool.server import Running
from train.annotation_tool.store import PhotoStore

POLY = {"op": "polygon", "id": 1, "points": [[10, 15], [49, 15], [49, 74], [10, 74]]}
A, B = "a" * 32, "b" * 32


@pytest.fixture
def server(tmp_path):
    write_photos(tmp_path / "photos", 2)
    with Running(PhotoStore(tmp_path / "photos", tmp_path / "ann"), max_body=200_000) as s:
        yield s, tmp_path


def request(server, method, path, body=None, headers=None):
    s, _ = server
    c = http.client.HTTPConnection("127.0.0.1", s.port, timeout=30)
    h = {"Host": f"127.0.0.1:{s.port}", **(headers or {})}
    data = None
    if body is not None:
        data = body if isinstance(body, bytes) else json.dumps(body).encode()
        h.setdefault("Content-Type", "application/json")
    c.request(method, path, body=data, headers=h)
    r = c.getresponse()
    out = r.status, r.read(), dict(r.getheaders())
    c.close()
    return out


def draft(server, token, expect, ops=(POLY,), steps=None, photo_id="p0", **extra):
    body = {"token": token, "expect": expect, "base": None, "ops": list(ops),
            "steps": [1] * len(ops) if steps is None else steps, "status": "in progress", "version": None, **extra}
    status, data, _ = request(server, "POST", f"/api/photos/{photo_id}/draft", body)
    return status, json.loads(data)


def draft_path(server, photo_id="p0"):
    return server[1] / "ann" / ".annotate" / "drafts" / f"{photo_id}.json"


def test_a_draft_is_offered_back_and_only_its_owner_replaces_it(server):
    status, r = draft(server, A, None)
    assert status == 200 and r["token"] == A
    status, body, _ = request(server, "GET", "/api/photos/p0/annotation")
    got = json.loads(body)["draft"]
    assert got["ops"] == [POLY] and got["steps"] == [1] and got["token"] == A and got["version"] is None
    status, r = draft(server, B, None)                      # a second page on the same photo
    assert status == 409 and "another page" in r["error"]
    assert json.loads(draft_path(server).read_text())["token"] == A
    status, r = draft(server, B, A)                         # it restored A's draft: it takes over
    assert status == 200
    status, body, _ = request(server, "POST", "/api/photos/p0/draft/discard", {"expect": A})
    assert status == 409 and draft_path(server).is_file()
    status, body, _ = request(server, "POST", "/api/photos/p0/draft/discard", {"expect": B})
    assert status == 200 and not draft_path(server).exists()


def test_a_save_removes_the_savers_draft_only(server):
    assert draft(server, A, None)[0] == 200
    save = {"base": None, "ops": [POLY], "status": "in progress", "version": None}
    status, body, _ = request(server, "POST", "/api/photos/p0/save", {**save, "draft": B})
    assert status == 200 and draft_path(server).is_file()             # another page's draft stays
    version = json.loads(body)["version"]
    status, body, _ = request(server, "POST", "/api/photos/p0/save", {**save, "version": version, "draft": A})
    assert status == 200 and not draft_path(server).exists()


@pytest.mark.parametrize("change, why", [
    ({"token": "NOT-HEX"}, b"field 'token'"),
    ({"expect": 5}, b"field 'expect'"),
    ({"status": "finished"}, b"field 'status'"),
    ({"version": 3}, b"field 'version'"),
    ({"ops": [{"op": "polygon", "id": 1, "points": [[1, 1]]}]}, b"edit 0 (polygon): field 'points'"),
    ({"ops": [POLY, POLY], "steps": [1]}, b"field 'steps'"),
    ({"steps": [True]}, b"field 'steps'"),
])
def test_bad_drafts_are_refused_naming_the_field(server, change, why):
    body = {"token": A, "expect": None, "base": None, "ops": [POLY], "steps": [1], "status": "done",
            "version": None, **change}
    status, data, _ = request(server, "POST", "/api/photos/p0/draft", body)
    assert status == 422 and why in data, data
    assert not draft_path(server).exists()


@pytest.mark.parametrize("headers, code", [
    ({"Host": "evil.example:80"}, 403), ({"Origin": "http://evil.example"}, 403),
    ({"Sec-Fetch-Site": "cross-site"}, 403), ({"Content-Type": "text/plain"}, 415),
])
def test_draft_routes_are_behind_the_guards(server, headers, code):
    body = {"token": A, "expect": None, "base": None, "ops": [POLY], "steps": [1], "status": "done", "version": None}
    assert request(server, "POST", "/api/photos/p0/draft", body, headers)[0] == code
    assert request(server, "POST", "/api/photos/p0/draft/discard", {"expect": None}, headers)[0] == code
    assert not draft_path(server).exists()
    big = {**body, "ops": [{"op": "scribble", "width": 2, "points": [[1, 1]] * 40000}], "steps": [1]}
    assert request(server, "POST", "/api/photos/p0/draft", big)[0] == 413


@pytest.mark.parametrize("path", ["/api/photos/..%2Fp0/draft", "/api/photos/%2e%2e/draft/discard",
                                  "/api/photos/nope/draft", "/api/photos/../secret/pixels"])
def test_draft_and_pixel_routes_take_listed_ids_only(server, path):
    method = "GET" if path.endswith("pixels") else "POST"
    status, _, _ = request(server, method, path, None if method == "GET" else {"expect": None})
    assert status == 404


def test_pixels_are_the_metrics_8_bit_srgb(server):
    status, body, headers = request(server, "GET", "/api/photos/p1/pixels")
    assert status == 200 and headers["content-type"] == "application/octet-stream"
    assert (headers["x-height"], headers["x-width"]) == (str(H), str(W))
    assert (np.frombuffer(body, np.uint8).reshape(H, W, 3) == photo(1)).all()
    assert "default-src 'self'" in headers["content-security-policy"]
