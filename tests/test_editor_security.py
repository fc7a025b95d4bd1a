"""The editor against a local attacker and a careless user, on the real server
(``affectlab editor`` as a subprocess on 127.0.0.1): no cookie ever (a browser sends the
cookies of 127.0.0.1 to every server there, whatever its port), the API only with the
token in its header, a chunked gigabyte cut off while it streams, a stale tab refused
(409) with the fresher draft kept, and ``--out`` never taking a user's folder."""
from __future__ import annotations

import json
import select
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path
from urllib.parse import urlsplit

import pytest

from studies.cli import main
from studies.editor.sessions import EditorError, PathRefused, SessionStore
from tests.browser_helpers import CHROMIUM, VIEWPORT, EditorProcess, apply_edit, launch_chromium, save_draft, wait_until

GIB = 1 << 30


@pytest.fixture(scope="module")
def server(neutral_bvh, tmp_path_factory):
    sessions = tmp_path_factory.mktemp("sessions") / "s"
    with EditorProcess(neutral_bvh, sessions, expert="E1") as proc:
        proc.sessions = sessions
        yield proc


def request(server, path, *, body=None, headers=None, method=None):
    """(status, headers, text) of one request to the running editor."""
    data = None if body is None else (body if isinstance(body, bytes) else json.dumps(body).encode())
    req = urllib.request.Request(server.base + path, data=data, method=method,
                                 headers={"Content-Type": "application/json", **(headers or {})})
    try:
        with urllib.request.urlopen(req, timeout=20) as r:
            return r.status, r.headers, r.read().decode()
    except urllib.error.HTTPError as exc:
        return exc.code, exc.headers, exc.read().decode()


def api(server, path, body=None):
    status, _, text = request(server, path, body=body, headers=server.auth)
    assert status == 200, text
    return json.loads(text)


# -- the token ---------------------------------------------------------------------------
API_ROUTES = [("GET", "/api/clip"), ("GET", "/api/config"), ("POST", "/api/session"), ("GET", "/api/session/E1"),
              ("POST", "/api/session/E1/heartbeat"), ("POST", "/api/session/E1/save"),
              ("POST", "/api/session/E1/finish"), ("GET", "/api/session/E1/sets/practice"),
              ("POST", "/api/validate"), ("POST", "/api/visibility")]


def test_no_cookie_ever_and_every_api_route_needs_the_header(server):
    api(server, "/api/session", {"expert": "E1"})
    seen = []
    for method, path in API_ROUTES:
        body = {"expert": "E1"} if method == "POST" else None
        cookie = {"Cookie": f"affectlab_editor_token={server.token}"}
        wrong = server.token[:-1] + ("y" if server.token.endswith("x") else "x")   # differs in its last letter
        for headers, query in (({}, ""), (cookie, ""), ({}, f"?token={server.token}"),
                               ({"X-Affectlab-Token": wrong}, "")):
            status, got, text = request(server, path + query, body=body, headers=headers, method=method)
            assert status == 403 and "needs its token" in text, (method, path, headers, query, status)
            seen.append(got)
        seen.append(request(server, path, body=body, headers=server.auth, method=method)[1])
    # the page and its static files hold nothing of a session: served without the token
    for path in ("/", "/?token=" + server.token, "/static/editor.js", "/static/index.html", "/static/vendor/uPlot.min.css"):
        status, got, text = request(server, path)
        assert status == 200 and server.token not in text, path
        assert "E1" not in text and "neutral_cycle" not in text, path
        seen.append(got)
    assert request(server, "/static/../server.py")[0] == 404
    assert all(h.get_all("Set-Cookie") is None for h in seen)
    assert all(h["Referrer-Policy"] == "no-referrer" for h in seen)
    # the address the editor prints has the token in its fragment, which no browser sends
    assert urlsplit(server.url).query == "expert=E1" and urlsplit(server.url).fragment == f"token={server.token}"


# -- a streamed body ---------------------------------------------------------------------
def peak_rss(pid: int) -> int:
    """The process's peak resident set (VmHWM), in bytes."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) * 1024
    raise AssertionError(f"/proc/{pid}/status has no VmHWM")


def stream_chunked(server, path, chunks):
    """POST ``chunks`` (a generator) as a chunked body, stopping as soon as the server
    answers; returns (status line, bytes sent)."""
    url = urlsplit(server.base)
    sent = 0
    with socket.create_connection((url.hostname, url.port), timeout=20) as sock:
        sock.sendall((f"POST {path} HTTP/1.1\r\nHost: 127.0.0.1:{url.port}\r\nContent-Type: application/json\r\n"
                      f"X-Affectlab-Token: {server.token}\r\nTransfer-Encoding: chunked\r\n\r\n").encode())
        try:
            for chunk in chunks:
                if select.select([sock], [], [], 0)[0]:
                    break                                   # the server has answered
                sock.sendall(b"%x\r\n%s\r\n" % (len(chunk), chunk))
                sent += len(chunk)
            else:
                sock.sendall(b"0\r\n\r\n")
        except (BrokenPipeError, ConnectionResetError):
            pass                                            # it answered and closed
        answer = read_response(sock)
    return answer.split(b"\r\n", 1)[0].decode(), answer, sent


def read_response(sock) -> bytes:
    """One HTTP response (headers and a Content-Length body) from ``sock``."""
    answer = b""
    while b"\r\n\r\n" not in answer or len(answer.split(b"\r\n\r\n", 1)[1]) < body_length(answer):
        more = sock.recv(65536)
        if not more:
            break
        answer += more
    return answer


def body_length(answer: bytes) -> int:
    for line in answer.split(b"\r\n\r\n", 1)[0].split(b"\r\n")[1:]:
        name, _, value = line.partition(b":")
        if name.strip().lower() == b"content-length":
            return int(value)
    return 0


def gigabyte(chunk_size=1 << 16):
    """1 GiB of a JSON-looking body, made as it is sent (the test holds one chunk)."""
    chunk = b" " * chunk_size
    yield b'{"set": {"features": [], "theme": "'
    for _ in range(GIB // chunk_size):
        yield chunk


def test_a_chunked_gigabyte_is_cut_off_while_it_streams(server):
    before = peak_rss(server.proc.pid)
    start = time.monotonic()
    status, answer, sent = stream_chunked(server, "/api/validate", gigabyte())
    grown = peak_rss(server.proc.pid) - before
    assert grown < 100 << 20, f"the server's peak resident set grew by {grown >> 20} MiB"
    assert status == "HTTP/1.1 413 Request Entity Too Large", answer[:300]
    assert sent < 64 << 20, f"{sent} bytes were sent before the answer"   # answered near 1 MiB, not 1 GiB
    assert b"over 1048576 bytes" in answer and b"connection: close" in answer.lower()
    assert time.monotonic() - start < 30
    # the server goes on serving; a chunked body under the limit is read as before
    status, answer, _ = stream_chunked(server, "/api/validate", iter([b'{"set": ', b'{"features": []}}']))
    assert status == "HTTP/1.1 200 OK", answer[:300]
    # a Content-Length over the limit is refused from the headers, before any body
    url = urlsplit(server.base)
    with socket.create_connection((url.hostname, url.port), timeout=20) as sock:
        sock.sendall((f"POST /api/validate HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Affectlab-Token: {server.token}\r\n"
                      f"Content-Length: {GIB}\r\n\r\n").encode())
        assert read_response(sock).startswith(b"HTTP/1.1 413 ")


# -- two tabs on one session -------------------------------------------------------------
def work(step, revision, edits):
    return {"step": step, "revision": revision,
            "set": {"theme": step, "features": [{"dof": dof, "rbfs": [{"alpha": a, "mu": 0.5, "sigma2": 0.05}]}
                                                for dof, a in edits.items()]}}


def test_a_stale_tab_is_refused_and_the_fresher_draft_kept(server):
    tab_a = api(server, "/api/session", {"expert": "T2"})["session"]
    tab_b = api(server, "/api/session", {"expert": "T2"})["session"]      # the same session, another tab
    assert tab_a["revision"] == tab_b["revision"] == 0
    saved = api(server, "/api/session/T2/save", work("practice", tab_b["revision"], {"Neck.Xrotation": 7.0}))
    assert saved["session"]["revision"] == 1
    draft = server.sessions / "experts" / "T2" / "practice.json"
    fresher = draft.read_bytes()
    for action in ("finish", "save"):                   # tab A, which never saw B's save
        status, _, text = request(server, f"/api/session/T2/{action}", headers=server.auth,
                                  body=work("practice", tab_a["revision"], {"Head.Xrotation": -20.0}))
        assert status == 409, text
        answer = json.loads(text)
        assert answer["stale"] is True and "another tab" in answer["error"] and "reload" in answer["error"]
    assert draft.read_bytes() == fresher                # B's draft is what is on disk
    session = json.loads((server.sessions / "experts" / "T2" / "session.json").read_text())
    assert session["current"] == "practice" and session["revision"] == 1
    assert session["steps"]["practice"]["status"] == "active"
    status, _, text = request(server, "/api/session/T2/save", headers=server.auth,
                              body={k: v for k, v in work("practice", 1, {}).items() if k != "revision"})
    assert status == 422 and "revision" in text         # a save must say which revision it builds on
    # A reloads (it reads the session again) and finishes from B's draft
    view = api(server, "/api/session/T2")
    assert view["current_set"]["features"][0]["dof"] == "Neck.Xrotation"
    done = api(server, "/api/session/T2/finish", work("practice", view["session"]["revision"], {"Neck.Xrotation": 7.0}))
    assert done["session"]["current"] != "practice" and done["session"]["revision"] == 2


# -- the sessions folder -----------------------------------------------------------------
def start_editor(neutral, out, timeout=60):
    return subprocess.run([sys.executable, "-m", "studies", "editor", str(neutral), "--out", str(out), "--port", "0"],
                          capture_output=True, text=True, timeout=timeout)


def test_out_on_a_users_folder_is_refused_and_the_file_unchanged(neutral_bvh, tmp_path, capsys):
    mine = tmp_path / "walks"
    mine.mkdir()
    (mine / "neutral.bvh").write_text("the user's own neutral\n")
    (mine / "notes.txt").write_text("mine\n")
    before = {p.name: (p.read_bytes(), p.stat().st_mtime_ns) for p in mine.iterdir()}
    done = start_editor(neutral_bvh, mine)
    assert done.returncode == 2 and done.stdout == "", done.stdout
    err = done.stderr.strip().splitlines()
    assert len(err) == 1 and "Traceback" not in done.stderr, done.stderr
    assert str(mine) in err[0] and "neutral.bvh" in err[0] and "not an editor sessions folder" in err[0]
    assert "new or empty folder" in err[0]
    assert {p.name: (p.read_bytes(), p.stat().st_mtime_ns) for p in mine.iterdir()} == before
    # a file, and an editor.json that is not the editor's marker, are refused the same way
    (tmp_path / "afile").write_text("x")
    theirs = tmp_path / "theirs"
    theirs.mkdir()
    (theirs / "editor.json").write_text('{"format": "something else"}')
    for out, message in ((tmp_path / "afile", "is a file, not a folder"), (theirs, "editor.json is not the marker")):
        assert main(["editor", str(neutral_bvh), "--out", str(out)]) == 2
        err = capsys.readouterr().err
        assert message in err and err.count("\n") == 1, err
    assert sorted(p.name for p in theirs.iterdir()) == ["editor.json"] and (tmp_path / "afile").read_text() == "x"


def test_an_earlier_sessions_folder_is_resumed_but_never_through_a_link(neutral_bvh, tmp_path):
    dofs = ["Neck.Xrotation"]
    store = SessionStore(tmp_path / "s", neutral_bvh, dofs)          # new: made, with its marker
    assert not store.resumed and json.loads((tmp_path / "s" / "editor.json").read_text())["format"]
    empty = tmp_path / "empty"
    empty.mkdir()
    assert not SessionStore(empty, neutral_bvh, dofs).resumed       # empty: taken
    store.open("E5")
    again = SessionStore(tmp_path / "s", neutral_bvh, dofs)          # its own earlier folder: resumed
    assert again.resumed and again.experts() == ["E5"]
    outside = tmp_path / "precious.txt"
    outside.write_text("keep me\n")
    (tmp_path / "s" / ".editor.lock").symlink_to(outside)           # the lock is opened with O_TRUNC
    with pytest.raises(PathRefused, match=".editor.lock is a symbolic link"):
        SessionStore(tmp_path / "s", neutral_bvh, dofs)
    assert outside.read_text() == "keep me\n"
    (tmp_path / "s" / ".editor.lock").unlink()
    (tmp_path / "t").mkdir()
    (tmp_path / "t" / "elsewhere").mkdir()
    SessionStore(tmp_path / "u", neutral_bvh, dofs)
    (tmp_path / "u" / "experts").rmdir()
    (tmp_path / "u" / "experts").symlink_to(tmp_path / "t" / "elsewhere")
    with pytest.raises(PathRefused, match="experts is a symbolic link"):
        SessionStore(tmp_path / "u", neutral_bvh, dofs)
    with pytest.raises(EditorError, match="not an editor sessions folder"):
        SessionStore(tmp_path / "t", neutral_bvh, dofs)
    assert list((tmp_path / "t" / "elsewhere").iterdir()) == []


# -- two tabs in a real browser ----------------------------------------------------------
def settled(path, quiet_s: float = 1.0, timeout_s: float = 20.0) -> bytes:
    """``path``'s bytes once they have not changed for ``quiet_s``."""
    import time

    last, since, deadline = path.read_bytes(), time.monotonic(), time.monotonic() + timeout_s
    while time.monotonic() - since < quiet_s:
        assert time.monotonic() < deadline, f"{path} kept changing for {timeout_s} s"
        time.sleep(0.1)
        now = path.read_bytes()
        if now != last:
            last, since = now, time.monotonic()
    return last


@pytest.mark.slow
@pytest.mark.skipif(not CHROMIUM.exists(), reason=f"Debian's chromium is not installed at {CHROMIUM}")
def test_a_stale_tab_in_the_browser_says_reload_and_reloads_the_fresher_draft(server, tmp_path):
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = launch_chromium(p)
        context = browser.new_context(viewport=VIEWPORT)
        tabs = []
        for _ in range(2):                                # two tabs of one browser on expert B7
            tab = context.new_page()
            tab.goto(server.page_url("B7"))
            wait_until(tab, "() => !!(window.affectlab && window.affectlab.ready) && window.affectlab.state().step === 'practice'")
            if tab.is_visible("#close-instructions"):
                tab.click("#close-instructions")
            tabs.append(tab)
        stale, fresh = tabs
        apply_edit(fresh, "Neck (neck)", "flex", [(-9, 0.5, 0.5)])
        save_draft(fresh, "practice")
        draft = server.sessions / "experts" / "B7" / "practice.json"
        kept = settled(draft)   # an autosave due before the Save press may land after it
        apply_edit(stale, "Head (head)", "flex", [(-15, 0.5, 0.5)])   # its autosave is refused
        wait_until(stale, "() => window.affectlab.state().stale")
        assert stale.is_visible("#stale") and "Reload this page" in stale.text_content("#stale")
        assert "another tab" in stale.text_content("#stale-detail")
        assert stale.is_disabled("#finish") and stale.is_disabled("#save")
        stale.screenshot(path=str(tmp_path / "stale_tab.png"))
        assert draft.read_bytes() == kept                 # the other tab's draft is what is on disk
        stale.click("#stale-reload")
        wait_until(stale, "() => !!(window.affectlab && window.affectlab.ready) && window.affectlab.state().step === 'practice'")
        assert [f["dof"] for f in stale.evaluate("() => window.affectlab.state().set.features")] == ["Neck.Xrotation"]
        assert not stale.is_visible("#stale")
        assert context.cookies() == []
        browser.close()
