"""The expert feature editor in a real browser: Debian's Chromium driven by Playwright
against the real server (``affectlab editor`` as a subprocess on a free port)."""
from __future__ import annotations

import io
import json
import urllib.error
import urllib.request

import numpy as np
import pytest

from motion_core import read_bvh
from motion_core.style import load_feature_set, synthesise
from tests.browser_helpers import (CHROMIUM, VIEWPORT, EditorProcess, apply_edit, open_editor,
                                   save_draft, wait_until)

pytestmark = [pytest.mark.skipif(not CHROMIUM.exists(), reason=f"Debian's chromium is not installed at {CHROMIUM} "
                                                                f"(scripts/setup.sh installs it)"),
              pytest.mark.slow]


@pytest.fixture(scope="module")
def server(neutral_bvh, tmp_path_factory):
    sessions = tmp_path_factory.mktemp("sessions")
    with EditorProcess(neutral_bvh, sessions) as proc:
        proc.sessions = sessions
        yield proc


def http(url, *, body=None, headers=None):
    req = urllib.request.Request(url, data=None if body is None else json.dumps(body).encode(),
                                 headers={"Content-Type": "application/json", **(headers or {})})
    try:
        with urllib.request.urlopen(req, timeout=10) as r:
            return r.status, r.read().decode()
    except urllib.error.HTTPError as exc:
        return exc.code, exc.read().decode()


def canvas_pixels(page):
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(page.locator("#figure").screenshot())).convert("RGB")).astype(int)


def canvas_point(page, joint):
    """Where ``joint`` is drawn, in pixels of the canvas screenshot."""
    p, box = page.evaluate(f"() => window.affectlab.jointScreen({json.dumps(joint)})"), page.locator("#figure").bounding_box()
    return p["x"] - box["x"], p["y"] - box["y"]


def begin(page):
    if page.is_visible("#close-instructions"):
        page.click("#close-instructions")


def drag_slider(page, selector, fraction):
    """Press the slider's thumb at its current value and drag it to ``fraction`` of its track."""
    box = page.locator(selector).bounding_box()
    lo, hi, value = (float(page.get_attribute(selector, a) or 0) for a in ("min", "max", "value"))
    y = box["y"] + box["height"] / 2
    page.mouse.move(box["x"] + 8 + (box["width"] - 16) * (value - lo) / (hi - lo), y)
    page.mouse.down()
    page.mouse.move(box["x"] + 8 + (box["width"] - 16) * fraction, y, steps=12)
    page.mouse.up()


def state(page):
    return page.evaluate("() => window.affectlab.state()")


def test_token_is_needed_and_the_page_opens_with_it(server, browser):
    # the page and its scripts hold nothing private: served to anyone; the API needs the header
    assert http(server.base + "/")[0] == 200 and http(server.base + "/static/editor.js")[0] == 200
    assert http(server.base + "/api/clip")[0] == 403
    assert http(f"{server.base}/api/clip?token={server.token}")[0] == 403     # not in the address
    assert http(server.base + "/api/clip", headers=server.auth)[0] == 200
    assert http(server.base + "/api/session", body={"expert": "E9"}, headers=server.auth)[0] == 200
    # a foreign Host (DNS rebinding) is refused
    assert http(server.base + "/api/clip", headers={"Host": "attacker.example", **server.auth})[0] == 400
    page = browser.new_page()
    page.goto(server.base + "/")
    wait_until(page, "() => document.getElementById('status').textContent.includes('has no token')")
    page.close()
    context = browser.new_context(viewport=VIEWPORT)
    page = context.new_page()
    page.goto(server.page_url())                         # the token in the fragment
    wait_until(page, "() => !!(window.affectlab && window.affectlab.ready)")
    assert "token" not in page.url and page.url == server.base + "/"   # gone from the address bar
    assert page.is_visible("#start-screen") and not page.is_visible("#editor-screen")
    page.fill("#expert-id", "E8")
    page.click("#start-form button")
    wait_until(page, "() => window.affectlab.state().step === 'practice'")
    assert page.is_visible("#instructions")  # a new expert sees the instructions first
    assert page.url == server.base + "/?expert=E8"       # a reload comes back to this session
    page.reload()                                        # the tab kept the token (sessionStorage)
    wait_until(page, "() => window.affectlab.ready && window.affectlab.state().step === 'practice'")
    assert context.cookies() == []                       # nothing for other servers on 127.0.0.1
    context.close()


def test_pick_joint_drag_slider_apply_changes_the_arm_and_undo_restores(server, browser):
    page = open_editor(browser, server.page_url("E1"))
    begin(page)
    page.click("#play")                                 # pause: screenshots of one frame
    page.uncheck("#preview")                            # the figure changes on Apply only
    x, y = canvas_point(page, "LeftForeArm")
    box = page.locator("#figure").bounding_box()
    page.mouse.click(box["x"] + x, box["y"] + y)        # pick the left elbow on the figure
    wait_until(page, "() => window.affectlab.state().joint === 'LeftForeArm'")
    assert state(page)["dof"] == "LeftForeArm.Xrotation"   # flexion, by the skeleton's geometry
    before = canvas_pixels(page)
    r, g, b = before[int(round(y)), int(round(x))]
    assert r > 150 and g < 90 and b < 90                # the selected joint is red
    page.check("#rbf0-on")
    drag_slider(page, "#rbf0-alpha", 0.95)
    drag_slider(page, "#rbf0-sigma", 1.0)
    alpha = float(page.input_value("#rbf0-alpha"))
    assert alpha > 30
    page.wait_for_timeout(150)
    assert np.abs(canvas_pixels(page) - before).max() < 40   # not applied yet: the figure waits
    page.click("#apply")
    wait_until(page, "() => window.affectlab.state().set.features.length === 1")
    page.wait_for_timeout(150)
    after = canvas_pixels(page)
    changed = np.argwhere(np.abs(after - before).max(axis=2) > 60)
    assert len(changed) > 40
    # every changed pixel lies around the forearm and hand, before or after the edit
    arm = np.array([canvas_point(page, j) for j in ("LeftForeArm", "LeftHand")] + [(x, y)])
    ys, xs = changed[:, 0], changed[:, 1]
    near = np.min(np.hypot(xs[:, None] - arm[None, :, 0], ys[:, None] - arm[None, :, 1]), axis=1)
    reach = np.hypot(*(arm[1] - arm[0])) + 40
    assert np.mean(near < reach) > 0.97, np.percentile(near, [50, 90, 99])
    legs = [canvas_point(page, j) for j in ("LeftLeg", "RightLeg", "LeftFoot", "RightFoot")]
    top = min(p[1] for p in legs) - 10
    assert not np.any(ys > top), "something below the knees changed"
    feature = state(page)["set"]["features"][0]
    assert feature["dof"] == "LeftForeArm.Xrotation" and feature["rbfs"][0]["alpha"] == pytest.approx(alpha)
    page.click("#undo")
    wait_until(page, "() => window.affectlab.state().set.features.length === 0")
    page.wait_for_timeout(150)
    assert np.abs(canvas_pixels(page) - before).max() < 40
    page.close()


def test_saved_json_synthesises_the_same_clip_as_the_library(server, browser, neutral_bvh, tmp_path):
    page = open_editor(browser, server.page_url("E2"))
    begin(page)
    apply_edit(page, "LeftArm (left shoulder)", "flex", [(12.5, 0.2, 0.08), (-7.3, 0.7, 0.15)])
    apply_edit(page, "Neck (neck)", "abd", [(9, 0.5, 0.5)])
    save_draft(page, "practice")
    saved = server.sessions / "experts" / "E2" / "practice.json"
    fset = load_feature_set(saved)                       # the CLI's reader
    assert [f.dof for f in fset.features] == ["LeftArm.Xrotation", "Neck.Zrotation"]
    assert fset.features[0].rbfs[1].sigma2 == pytest.approx(0.15 ** 2)
    neutral = read_bvh(neutral_bvh)
    library = synthesise(neutral, fset).positions()
    shown = np.array(page.evaluate("() => window.affectlab.committedPositions()"))
    assert shown.shape == library.shape
    np.testing.assert_allclose(shown, library, atol=1e-6)  # the page's forward kinematics = the library's
    assert np.abs(library - neutral.positions()).max() > 5  # and the edit moved something
    from studies.cli import main

    out = tmp_path / "styled.bvh"
    assert main(["style", "synthesise", str(neutral_bvh), "--features", str(saved), "-o", str(out)]) == 0
    np.testing.assert_allclose(read_bvh(out).positions(), shown, atol=1e-4)
    # the live visibility figures are the library's for the same set
    from studies.editor.source import load_source

    expected = load_source(neutral_bvh).visibility(fset)
    # the figures arrive from the server after the edit: wait for those, not the neutral's 0
    px = float(wait_until(page, "() => Number(document.getElementById('visibility').dataset.maxPx) > 0 && "
                                "document.getElementById('visibility').dataset.maxPx"))
    assert px == pytest.approx(expected["max_px"], rel=1e-9)
    page.close()


def test_save_reload_finish_load_and_resume_after_the_server_stops(neutral_bvh, browser, tmp_path):
    sessions = tmp_path / "sessions"
    with EditorProcess(neutral_bvh, sessions, expert="E3") as first:
        page = open_editor(browser, first.url)
        begin(page)
        apply_edit(page, "Head (head)", "flex", [(-15, 0.5, 0.5)])
        save_draft(page, "practice")
        practice = state(page)["set"]
        page.reload()                                   # the browser stops and comes back
        wait_until(page, "() => window.affectlab.ready && window.affectlab.state().step === 'practice'")
        assert state(page)["set"]["features"] == practice["features"]
        page.click("#finish")
        page.click("#finish-yes")
        wait_until(page, "() => window.affectlab.state().step !== 'practice'")
        session = json.loads((sessions / "experts" / "E3" / "session.json").read_text())
        first_theme = session["order"][0]
        assert sorted(session["order"]) == sorted(["happy", "sad", "energetic", "tired", "feminine", "masculine"])
        assert session["steps"]["practice"]["status"] == "finished" and session["current"] == first_theme
        assert session["steps"]["practice"]["seconds"] > 0
        assert state(page)["set"]["features"] == [] and "Theme 1 of 6" in page.text_content("#step-banner")
        page.select_option("#load-which", "practice")   # load a set saved earlier
        page.click("#load")
        wait_until(page, "() => window.affectlab.state().set.features.length === 1")
        page.click("#finish")
        page.click("#finish-yes")
        wait_until(page, f"() => window.affectlab.state().step !== '{first_theme}'")
        second_theme = state(page)["step"]
        page.close()
    finished = load_feature_set(sessions / "experts" / "E3" / f"{first_theme}.json")
    assert finished.metadata["status"] == "finished" and finished.features[0].rbfs[0].alpha == -15
    with EditorProcess(neutral_bvh, sessions, expert="E3") as second:  # a new server, a new token
        assert second.token != first.token
        page = open_editor(browser, second.url)
        wait_until(page, "() => window.affectlab.state().step !== null")
        assert state(page)["step"] == second_theme and "Theme 2 of 6" in page.text_content("#step-banner")
        assert not page.is_visible("#instructions")
        revision = state(page)["session"]["revision"]
        for theme in session["order"][1:]:              # the other themes, straight through the API
            body = {"step": theme, "set": {"theme": theme, "features": []}, "revision": revision}
            status, text = http(f"{second.base}/api/session/E3/finish", body=body, headers=second.auth)
            assert status == 200, text
            revision = json.loads(text)["session"]["revision"]
        page.reload()
        wait_until(page, "() => window.affectlab.ready")
        assert page.is_visible("#done-screen") and not page.is_visible("#editor-screen")
        page.close()


def test_paths_outside_the_session_folder_are_refused(server, tmp_path):
    auth = server.auth
    assert http(server.base + "/api/session", body={"expert": "E4"}, headers=auth)[0] == 200
    status, text = http(server.base + "/api/session", body={"expert": "../../etc"}, headers=auth)
    assert status == 422 and "expert" in text
    for name in ("session", "..", "%2E%2E"):            # session.json is not a set; no climbing out
        status, text = http(f"{server.base}/api/session/E4/sets/{name}", headers=auth)
        assert status == 400 and "step must be one of" in text, name
    assert http(f"{server.base}/api/session/..%2F..%2Ftmp/sets/happy", headers=auth)[0] in (400, 404)
    outside = tmp_path / "outside.json"
    outside.write_text(json.dumps({"theme": "x", "features": []}))
    (server.sessions / "experts" / "E4" / "happy.json").symlink_to(outside)  # a link out of the folder
    status, text = http(f"{server.base}/api/session/E4/sets/happy", headers=auth)
    assert status == 403 and "outside the sessions folder" in text
    body = {"step": "practice", "set": {"theme": "p", "features": [{"dof": "../etc.Xrotation", "rbfs": [
        {"alpha": 1, "mu": 0.5, "sigma2": 0.1}]}]}, "revision": 0}
    status, text = http(f"{server.base}/api/session/E4/save", body=body, headers=auth)
    assert status == 400 and "not a rotation channel" in text
    assert oversized_status(server, "/api/validate", 2 << 20) == 413


def oversized_status(server, path, size):
    """The status a request announcing a ``size``-byte body gets, from the headers alone
    (the server answers before the body; sending it all would race the server's close)."""
    import http.client
    from urllib.parse import urlparse

    url = urlparse(server.base)
    conn = http.client.HTTPConnection(url.hostname, url.port, timeout=10)
    try:
        conn.putrequest("POST", path)
        for key, value in (("Content-Type", "application/json"), ("Content-Length", str(size)),
                           ("X-Affectlab-Token", server.token)):
            conn.putheader(key, value)
        conn.endheaders()
        return conn.getresponse().status
    finally:
        conn.close()
