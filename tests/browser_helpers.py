"""Driving the real editor from tests and benchmarks: the server as a subprocess of the
``affectlab`` command, Debian's Chromium through Playwright (never a downloaded browser).
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from urllib.parse import parse_qs, urlsplit

CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-first-run"]
VIEWPORT = {"width": 1500, "height": 960}


def launch_chromium(playwright):
    """Debian's Chromium, headless, with the flags above."""
    return playwright.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_FLAGS)


class EditorProcess:
    """``affectlab editor SOURCE --out SESSIONS --port 0 [--expert ID]`` running; ``url`` is
    the address it printed (with its token)."""

    def __init__(self, source, sessions, *, expert: str | None = None):
        cmd = [sys.executable, "-m", "studies", "editor", str(source), "--out", str(sessions), "--port", "0"]
        if expert:
            cmd += ["--expert", expert]
        self.proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                     env={**os.environ, "PYTHONUNBUFFERED": "1"})
        self.url = None
        for line in self.proc.stdout:  # ends when the process exits without an address
            if line.startswith("open "):
                self.url = line.split()[1]
                break
        if self.url is None:
            self.stop()
            raise RuntimeError(f"the editor did not start: {self.proc.stderr.read()[-2000:]}")
        parts = urlsplit(self.url)
        self.base = f"{parts.scheme}://{parts.netloc}"
        self.token = parse_qs(parts.fragment)["token"][0]   # the fragment: never sent to the server

    def page_url(self, expert: str | None = None) -> str:
        return f"{self.base}/" + (f"?expert={expert}" if expert else "") + f"#token={self.token}"

    @property
    def auth(self) -> dict:
        """The header every API call carries."""
        return {"X-Affectlab-Token": self.token}

    def stop(self) -> None:
        stop_server(self.proc)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()


def wait_until(page, js: str, timeout: float = 20.0):
    """Poll ``js`` (a function expression) in the page until it returns a truthy value.
    (Playwright's own wait_for_function evaluates strings, which the page's CSP forbids.)"""
    deadline = time.monotonic() + timeout
    while True:
        value = page.evaluate(js)
        if value:
            return value
        if time.monotonic() > deadline:
            raise TimeoutError(f"page never satisfied {js}; status line: {page.text_content('#status')!r}")
        time.sleep(0.05)


def open_editor(browser, url: str):
    """A new page on ``url``, once the editor is ready."""
    page = browser.new_page(viewport=VIEWPORT)
    page.goto(url)
    wait_until(page, "() => !!(window.affectlab && window.affectlab.ready)")
    return page


def apply_edit(page, joint_label: str, plane: str, rbfs) -> None:
    """Through the page's controls: select the joint (its label in the list) and the axis
    (flex, abd or twist), set up to three RBFs ``(alpha, mu, sigma)`` and press Apply."""
    page.select_option("#joint-select", label=joint_label)
    page.check(f"#axis-options input[data-plane='{plane}']")
    for k, (alpha, mu, sigma) in enumerate(rbfs):
        page.check(f"#rbf{k}-on")
        page.fill(f"#rbf{k}-alpha", str(alpha))
        page.fill(f"#rbf{k}-mu", str(mu))
        page.fill(f"#rbf{k}-sigma", str(sigma))
    page.click("#apply")


def save_draft(page, step: str) -> None:
    """Press Save and wait for the page to report it."""
    page.click("#save")
    wait_until(page, f"() => document.getElementById('status').textContent.startsWith('saved {step}')")


def stop_server(proc) -> None:
    """Stop a server process as Ctrl-C would (SIGINT: it shuts down cleanly), killing it
    after 10 s, and close its pipes."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    for stream in (proc.stdout, proc.stderr):
        stream.close()
