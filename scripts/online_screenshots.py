"""Screenshots of every screen of the online page (Debian's Chromium via Playwright), at a
laptop size and a phone size, for the README and the how-to:

    .venv/bin/python scripts/online_screenshots.py [OUT]      # default: screenshots/

On the small study of the online tests (tests/online_helpers.py), built into a site and
served by ``affectlab online serve`` on 127.0.0.1: the browser check, the consent's first
and last pages, the fields, instructions, a choice and a rating trial with the answer line,
the practice end, a break, each questionnaire item, the debriefing and the end; at the
phone size also the refusal of a window too small. The study refuses phones and windows
under 800 x 600 (its browser rules), so for the phone's screens this script alone relaxes
the rules in the page's copy of GET /api/study and the window size in its consent (marked
in the file names: ``390x844-...``); nothing else is changed.
"""
from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests.browser_helpers import launch_chromium, wait_until  # noqa: E402
from tests.online_helpers import OnlineServer, advance, make_online_study  # noqa: E402


def _relax(page) -> None:
    def study(route):
        response = route.fetch()
        info = response.json()
        info["browser_rules"].update(min_width=0, min_height=0, allow_touch=True)
        route.fulfill(response=response, body=json.dumps(info))

    def consent(route):
        body = json.loads(route.request.post_data)
        body["browser"].update(width=1280, height=800)
        route.continue_(post_data=json.dumps(body))
    page.route("**/api/study", study)
    page.route("**/api/consent", consent)


def shoot(browser, base: str, out: Path, width: int, height: int, *, phone: bool = False, refuse: bool = False):
    """One session's screens at ``width`` x ``height`` into ``out``."""
    context = browser.new_context(viewport={"width": width, "height": height}, has_touch=phone, is_mobile=phone)
    page = context.new_page()
    name = lambda n: page.screenshot(path=str(out / f"{width}x{height}-{n}.png"))  # noqa: E731
    if phone and not refuse:
        _relax(page)
    page.goto(f"{base}/?id=shot{width}x{height}{int(time.time())}{int(refuse)}")
    wait_until(page, "() => !!(window.affectlab && window.affectlab.state().ready)")
    wait_until(page, "() => window.affectlab.state().screen === 'browser-check'")
    name("00-browser-check")
    if refuse:
        wait_until(page, "() => !!document.getElementById('browser-check-max-size-btn')")
        name("00-window-too-small")
        page.click("#browser-check-max-size-btn")
        wait_until(page, "() => window.affectlab.state().screen === 'refused'")
        name("00-refused")
        return context.close()
    wait_until(page, "() => window.affectlab.state().screen === 'fullscreen'")
    name("01-browser-ready")
    for screen, file in (("consent", "02-consent"), ("consent-last", "03-consent-last")):
        advance(page, lambda s, screen=screen: s.get("screen") == screen)
        name(file)
    page.click("button:has-text('I agree')")
    wait_until(page, "() => window.affectlab.state().screen === 'fields'")
    page.keyboard.press("2")
    page.fill("input[name=age]", "34")
    name("04-fields")
    advance(page, lambda s: s.get("screen") == "instructions")
    name("05-instructions")
    for screen, key, file in (("trial", "2", "06-trial-choice"), ("practice-end", None, "07-practice-end"),
                              ("break", None, "08-break"), ("rating", "5", "09-trial-rating")):
        if screen == "rating":
            advance(page, lambda s: s.get("screen") == "trial" and s.get("trial_index") == 4)
        else:
            advance(page, lambda s, screen=screen: s.get("screen") == screen)
        if key:
            time.sleep(0.6)          # the stimulus on, then an answer: the answer line shows it
            page.keyboard.press(key)
            time.sleep(0.3)
        name(file)
    while True:
        s = advance(page, lambda s: s.get("screen") in ("item", "debriefing") and (s.get("trial_index") or 0) >= 6)
        if s["screen"] == "debriefing":
            break
        time.sleep(0.2)
        name(f"10-item-{s['trial_index']}")
        advance(page, lambda t, k=s["trial_index"]: t.get("trial_index") != k or t.get("screen") != "item")
    name("11-debriefing")
    advance(page, lambda s: s.get("screen") == "end")
    name("12-end")
    context.close()


def main():
    from playwright.sync_api import sync_playwright

    from studies.online.site import build_site

    out = Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "screenshots")
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        build_site(make_online_study(tmp / "study"), tmp / "site")
        server = OnlineServer(tmp / "site", tmp / "data", tmp / "identity.key")
        try:
            with sync_playwright() as p:
                browser = launch_chromium(p)
                shoot(browser, server.base, out, 1280, 800)
                shoot(browser, server.base, out, 390, 844, phone=True)
                shoot(browser, server.base, out, 390, 844, phone=True, refuse=True)
                browser.close()
        finally:
            server.stop()
    print(f"wrote {len(list(out.glob('*.png')))} screenshots into {out}")


if __name__ == "__main__":
    main()
