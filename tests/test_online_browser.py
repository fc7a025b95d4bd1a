"""The online study in a real browser: Debian's Chromium driven by Playwright, by keys and
the mouse, against the real server (``affectlab online serve`` as a subprocess on
127.0.0.1) for a small built study (tests/online_helpers.py): a whole session from the
browser check to the debriefing, and a network cut then a reload in mid-session."""
from __future__ import annotations

from collections import Counter
from urllib.parse import urlencode

import pytest

from tests.browser_helpers import CHROMIUM, wait_until
from tests.online_helpers import PROLIFIC, OnlineServer, advance, make_online_study

pytestmark = [pytest.mark.skipif(not CHROMIUM.exists(), reason=f"Debian's chromium is not installed at {CHROMIUM} "
                                                                f"(scripts/setup.sh installs it)"),
              pytest.mark.slow]
VIEWPORT = {"width": 1280, "height": 800}
CODE = "C0DE1234"


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    from studies.online.site import build_site

    base = tmp_path_factory.mktemp("online")
    build_site(make_online_study(base / "study"), base / "site")
    proc = OnlineServer(base / "site", base / "data", base / "identity.key", "--completion-code", CODE)
    yield proc
    proc.stop()


def planned(server, pid):
    """The trial indices the server will hold for ``pid`` when every item is asked."""
    from studies.config import load_study

    return [t.trial_index for t in load_study(server.data.parent / "site" / "study" / "study.yaml").trials(pid, 1)]


def rows_of(server, pid):
    return [r for r in server.rows() if r["participant_id"] == pid]


def open_page(browser, server, query, errors):
    context = browser.new_context(viewport=VIEWPORT)
    page = context.new_page()
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(f"{server.base}/?{urlencode(query)}")
    wait_until(page, "() => !!(window.affectlab && window.affectlab.state().ready)")
    return context, page


def serious(errors):
    """Console errors but the favicon's 404 and the CSP's refusals of jsPsych's inline
    style attributes (app.css lays those out)."""
    return [e for e in errors if "favicon" not in e and "404" not in e and "inline style" not in e
            and "style-src" not in e and "ERR_INTERNET_DISCONNECTED" not in e]


def test_a_whole_session_by_keys_and_mouse_ends_with_the_redirect_after_every_trial_is_stored(server, browser):
    errors, seen, redirected = [], [], []
    context, page = open_page(browser, server, PROLIFIC, errors)

    def prolific(route):          # the redirect: nothing leaves the machine; what the server holds then
        redirected.append((route.request.url, len(server.rows())))
        route.fulfill(status=200, body="completed", content_type="text/plain")
    context.route("https://app.prolific.com/**", prolific)
    s = advance(page, lambda s: s.get("screen") == "item", seen=seen)          # keys up to the first item
    question = page.locator(".affectlab-item-question")          # the server's text shown as text, never markup
    assert question.text_content() == "What did you look at <i>most</i>?" and not page.locator("#study i").count()
    assert page.locator("#study script").count() == 0
    s = advance(page, lambda s: s.get("screen") == "item" and s.get("trial_index") == 7, mouse=True, seen=seen)
    wait_until(page, "() => { const i = document.querySelector('img.affectlab-media'); return i && i.naturalWidth === 120 }")
    s = advance(page, lambda s: s.get("screen") == "debriefing", mouse=True, seen=seen)   # the items by mouse
    assert s["finished"] and s["pending"] == 0
    pid = s["participant_id"]
    rows = rows_of(server, pid)
    assert sorted(int(r["trial_index"]) for r in rows) == planned(server, pid)   # every trial once, yes/no's follow-up too
    advance(page, lambda s: s.get("screen") == "end", seen=seen)
    assert not redirected
    page_history = page.evaluate("() => window.affectlab.history()")
    with page.expect_navigation():
        page.keyboard.press("Space")
    assert page.text_content("body") == "completed"
    assert redirected == [(f"https://app.prolific.com/submissions/complete?cc={CODE}", len(rows))]
    seen = page_history
    for screen in ("browser-check", "fullscreen", "consent", "consent-last", "fields", "instructions", "trial",
                   "practice-end", "break", "item-description", "item", "debriefing", "end"):
        assert screen in seen, f"never shown: {screen} (shown: {seen})"
    by_item = {r["item_id"]: r for r in rows if r["item_id"] != "n/a"}
    assert by_item["fun"]["response"] == "yes" and by_item["fun.follow_up"]["response"] == "4"   # mouse: 4th point
    assert by_item["comments"]["text_answer"] == "fine <b>thanks</b>"                            # as typed, as text
    assert {r["response_source"] for r in rows if r["item_id"] not in ("n/a", "years", "comments")} == {"mouse"}
    assert all(r["response_source"] == "keyboard" for r in rows if r["item_id"] == "n/a")
    assert not serious(errors), errors
    context.close()


def test_trials_answered_offline_arrive_once_and_a_reload_resumes_at_the_first_trial_not_stored(server, browser):
    errors = []
    context, page = open_page(browser, server, {"id": "offline-1"}, errors)
    s = advance(page, lambda s: s.get("screen") == "trial" and s.get("posted") >= 1)
    pid = s["participant_id"]
    context.set_offline(True)                                 # the network cut for three trials
    s = advance(page, lambda s: s.get("screen") == "trial" and s.get("pending") >= 3)
    assert len(rows_of(server, pid)) == s["posted"] == 1     # nothing arrived; the queue (localStorage) holds them
    assert page.evaluate("() => Object.keys(localStorage).filter(k => k.endsWith(':queue')).length") == 1
    context.set_offline(False)
    s = advance(page, lambda s: s.get("screen") == "item" and s.get("pending") == 0 and s.get("posted") >= 7)
    at = s["trial_index"]
    assert sorted(int(r["trial_index"]) for r in rows_of(server, pid)) == list(range(at))   # each once, in order
    page.reload()                                             # in mid-session: the same tab goes on
    wait_until(page, "() => !!(window.affectlab && window.affectlab.state().ready)")
    s = advance(page, lambda s: s.get("screen") in ("trial", "item"))
    assert s["trial_index"] == at and s["attempt"] == 2 and s["participant_id"] == pid
    advance(page, lambda s: s.get("screen") == "debriefing")
    rows = rows_of(server, pid)
    assert sorted(int(r["trial_index"]) for r in rows) == planned(server, pid)
    assert Counter(r["attempt"] for r in rows) == Counter({"1": at, "2": len(rows) - at})
    assert not serious(errors), errors
    context.close()
