"""Security of the web app: oversized uploads, path-like parameters, non-local binds."""

from __future__ import annotations

import re

import pytest
from server import UPLOAD_LIMIT, free_port, goto, start

from upsetlab.ui.context import UiContext, check_name, looks_like_path
from upsetlab.ui.security import FRAMING

TRAVERSALS = ["../../etc/passwd", "..%2F..%2Fetc%2Fpasswd", "/etc/passwd", "~/x.yaml",
              "C:\\Windows\\win.ini", "gtm/../../x", "a\\..\\b", "%2e%2e"]  # fmt: skip


@pytest.mark.parametrize("value", TRAVERSALS)
@pytest.mark.parametrize("param", ["model", "id", "from", "anything"])
def test_path_like_parameter_refused_before_any_page(app_server, param, value):
    status, body, _ = app_server.get(f"/models?{param}={value}")
    assert status == 400, (param, value)
    assert body.startswith("refused:") and "looks like a file path" in body


@pytest.mark.parametrize("path", ["/models/../jobs", "/%2e%2e/etc/passwd", "/models/%2E%2E/x"])
def test_path_traversal_in_the_address_refused(app_server, path):
    status, body, _ = app_server.get(path)
    assert status == 400 and "not a plain path" in body


def test_page_checks_names_again_and_never_reads_a_path(tmp_path):
    """The context resolves names only: an existing spec file given as a name is refused."""
    spec = tmp_path / "plane.yaml"
    spec.write_text("schema: upsetlab.aircraft/1\n")
    ctx = UiContext(db_url=f"sqlite:///{tmp_path / 's.sqlite'}")
    for bad in (str(spec), "plane.yaml/..", "..", "../plane", "x/y"):
        with pytest.raises(Exception, match="not a model name"):
            ctx.resolve_spec(bad)
    assert looks_like_path(str(spec)) and not looks_like_path("gtm~1a2b3c4d")
    assert check_name("gtm_stuck-aileron.v2") == "gtm_stuck-aileron.v2"
    assert ctx.resolve_spec("gtm").name  # a built-in name resolves
    with pytest.raises(Exception, match="'gtm' is a built-in model"):
        ctx.check_new_model_name("gtm")  # a stored 'gtm' would be hidden by the built-in one
    assert ctx.check_new_model_name("my_gtm") == "my_gtm"
    ctx.close()


def test_oversized_upload_refused(app_server):
    """By its Content-Length (413 before the body is read) and, chunked, by its bytes."""
    url = "/_nicegui/client/abc/upload/1"
    big = b"x" * (UPLOAD_LIMIT + FRAMING + 1)
    status, body, _ = app_server.get(
        url, data=big, method="POST", headers={"Content-Type": "application/octet-stream"}
    )
    assert status == 413 and f"limit of {UPLOAD_LIMIT} bytes" in body

    def chunks():
        for _ in range(4):
            yield b"y" * ((UPLOAD_LIMIT + FRAMING) // 3)

    import http.client

    host, port = app_server.url.split("//")[1].split("/")[0].split(":")
    conn = http.client.HTTPConnection(host, int(port), timeout=30)
    conn.request("POST", url, body=chunks(), encode_chunked=True,
                 headers={"Transfer-Encoding": "chunked"})  # fmt: skip
    r = conn.getresponse()
    assert r.status == 413
    conn.close()


def test_non_local_bind_without_token_gets_a_generated_one(tmp_path):
    port = free_port()
    srv = start(["-m", "upsetlab.cli", "ui", "--host", "0.0.0.0", "--port", str(port),
                 "--db", f"sqlite:///{tmp_path / 's.sqlite'}"])  # fmt: skip
    try:
        assert any("generated an access token" in line for line in srv.stderr)
        m = re.search(r"\?token=([A-Za-z0-9_.-]{16,})$", srv.url)
        assert m, srv.url
        token = m.group(1)
        status, body, _ = srv.get("/")
        assert status == 401 and body.startswith("unauthorized")
        assert srv.get("/?token=wrong" + "x" * 20)[0] == 401
        assert srv.get("/_nicegui_ws/socket.io/?EIO=4&transport=polling")[0] == 401
        status, _, headers = srv.get(f"/models?token={token}")
        assert status == 303 and headers["location"] == "/models"
        cookie = headers["set-cookie"].split(";")[0]
        assert "HttpOnly" in headers["set-cookie"] and "SameSite=Strict" in headers["set-cookie"]
        assert srv.get("/models", headers={"Cookie": cookie})[0] == 200
        assert srv.get("/models", headers={"X-Upsetlab-Token": token})[0] == 200
        assert srv.get("/models", headers={"Authorization": f"Bearer {token}"})[0] == 200
    finally:
        srv.stop()


def test_cli_refuses_a_short_token_and_says_how_to_install(monkeypatch, capsys):
    import importlib.util

    from upsetlab.cli import main

    with pytest.raises(SystemExit) as e:
        main(["ui", "--host", "0.0.0.0", "--token", "short"])
    assert e.value.code == 2
    assert "--token: give at least 16 characters" in capsys.readouterr().err
    real = importlib.util.find_spec
    monkeypatch.setattr(
        importlib.util, "find_spec", lambda name, *a: None if name == "nicegui" else real(name, *a)
    )
    with pytest.raises(SystemExit) as e:
        main(["ui"])
    err = capsys.readouterr().err.strip().splitlines()
    assert e.value.code == 2
    assert err == ["error: the web UI needs NiceGUI and plotly: pip install 'upsetlab[ui]'"]


def test_oversized_upload_refused_in_the_wizard(app_server, tmp_path, new_page):
    """The page's uploader refuses a file over the limit before sending it, and says so."""
    big = tmp_path / "big.csv"
    big.write_text("alpha,CZ\n" + "0.1,0.2\n" * (UPLOAD_LIMIT // 8 + 10))
    assert big.stat().st_size > UPLOAD_LIMIT
    with new_page() as page:
        sent = []
        page.on("request", lambda r: sent.append(r.url) if "/upload/" in r.url else None)
        goto(page, app_server.url + "wizard")
        page.get_by_text("Aerodynamics", exact=True).first.click()
        page.get_by_test_id("tab-identify").click()
        page.get_by_test_id("csv-upload").locator("input[type=file]").set_input_files(str(big))
        msg = page.get_by_test_id("upload-error")
        msg.get_by_text(f"larger than the limit of {UPLOAD_LIMIT} bytes").wait_for()
        assert sent == []  # never sent (the server would answer 413 anyway: test above)
        assert page.get_by_test_id("csv-info").inner_text() == ""


def test_local_server_answers_only_to_localhost_names(app_server):
    """DNS rebinding: a page elsewhere reaching 127.0.0.1 through its own domain name."""
    for host in ("evil.example", "evil.example:8080", "10.0.0.5"):
        status, body, _ = app_server.get("/models", headers={"Host": host})
        assert status == 421 and "only to localhost" in body, host
    port = app_server.url.split(":")[2].split("/")[0]
    for host in (f"localhost:{port}", f"127.0.0.1:{port}", f"[::1]:{port}"):
        assert app_server.get("/jobs", headers={"Host": host})[0] == 200, host
