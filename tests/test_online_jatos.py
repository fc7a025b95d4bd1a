"""The site without a server (``online build --platform jatos|static``) and ``online import``:
the JATOS archive's layout and study properties; a whole static-site session in Debian's
Chromium (the site served by a plain file server on 127.0.0.1; a reload in mid-session
resumes from the browser's storage), its downloaded results
imported into a data folder that ``additivity analyze`` reads; a JATOS session of the same
page, with ``jatos.js`` replaced by a stand-in the test serves (JATOS's own script comes
from a JATOS server, which is not available here: the stand-in keeps what the page appends
with ``jatos.appendResultData``), its results packed as JATOS's results archive and
imported likewise; a second import adds nothing; a tampered file is refused in one line
and nothing is written."""
from __future__ import annotations

import functools
import hashlib
import json
import threading
import zipfile
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer

import pytest

from tests.browser_helpers import CHROMIUM, launch_chromium, wait_until
from tests.conftest import run_cli
from tests.online_helpers import PROLIFIC, advance, make_online_study

SLOTS = 4
VIEWPORT = {"width": 1280, "height": 800}
FAKE_JATOS = """window.jatos = (function () {   // a stand-in for JATOS's jatos.js (the test's, not JATOS's)
  const j = { studyResultId: 7, componentResultId: 9, workerId: 42, urlQueryParameters: {}, data: "", ended: null };
  j.onLoad = (callback) => { setTimeout(callback, 0); };
  j.appendResultData = (text) => { j.data += text; return Promise.resolve(); };
  j.submitResultData = (text) => { j.data = text; return Promise.resolve(); };
  j.endStudy = (successful, message) => { j.ended = [successful, message]; return Promise.resolve(); };
  return j;
})();
"""


@pytest.fixture(scope="module")
def sites(tmp_path_factory):
    from studies.online.site import build_site

    from studies.additivity.build import build_study
    from studies.additivity.config import validate_additivity
    from tests.test_pilot import TINY

    base = tmp_path_factory.mktemp("serverless")
    build_study(validate_additivity(TINY), base / "additivity", progress=False)    # what additivity analyze reads
    build_site(base / "additivity", base / "static", platform="static", slots=SLOTS)
    build_site(make_online_study(base / "study"), base / "jatos", platform="jatos", slots=SLOTS,    # every item type
               completion_code="C0DE1234")
    return base


class FileServer:
    """A plain web server of one folder on 127.0.0.1 (what a static host or JATOS's assets
    serving does: files, nothing else)."""

    def __init__(self, folder):
        class Quiet(SimpleHTTPRequestHandler):
            def log_message(self, *args):
                pass
        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(folder)))
        self.base = f"http://127.0.0.1:{self.httpd.server_address[1]}"
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()

    def stop(self):
        self.httpd.shutdown()
        self.httpd.server_close()


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = launch_chromium(p)
        yield b
        b.close()


def run_session(browser, site, query, *, jatos=False, reload_after=None):
    """A whole session on the site's public folder, by keys (the page reloaded once
    ``reload_after`` trials are saved); returns (page state, context, page, server)."""
    from urllib.parse import urlencode

    server = FileServer(site / "public")
    context = browser.new_context(viewport=VIEWPORT, accept_downloads=True)
    if jatos:
        context.route("**/jatos.js", lambda route: route.fulfill(status=200, body=FAKE_JATOS,
                                                                 content_type="text/javascript"))
    page = context.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(f"{server.base}/?{urlencode(query)}")
    wait_until(page, "() => !!(window.affectlab && window.affectlab.state().ready)")
    plan = None
    while True:      # the choice trials answered right (the analysis's validation block), all else as advance does
        s = advance(page, lambda s: s.get("screen") in ("trial", "end"), timeout=60)
        if s["screen"] == "end":
            break
        if reload_after is not None and s["posted"] >= reload_after:
            page.reload()                      # the same tab goes on: the run and its records are in localStorage
            wait_until(page, "() => !!(window.affectlab && window.affectlab.state().ready)")
            reload_after = None
            continue
        plan = plan or json.loads((site / "public" / "plans" / f"{query.get('n', 3)}.json").read_text())
        entry = next(t for t in plan["trials"] if t["trial_index"] == s["trial_index"])
        q = entry["question"]       # ratings that vary (the analysis normalises within a class), choices right
        key = str(q["low"] + s["trial_index"] % min(9, q["high"] - q["low"] + 1)) if q["type"] != "choice" else next(
            c["key"] for c in entry["question"]["choices"] if c["label"] == entry["stimulus"]["id"].split("_")[-1])
        answer(page, s["trial_index"], key)
    page.keyboard.press("Space")
    s = wait_until(page, "() => window.affectlab.state().screen === 'closed' && window.affectlab.state()")
    assert not errors, errors
    return s, context, page, server


def answer(page, index, key):
    """Press ``key`` until the trial takes it (it ignores keys before the stimulus), then Return."""
    import time

    from tests.online_helpers import state

    deadline = time.monotonic() + 15
    while not (page.text_content(".affectlab-answer") or "").strip() and time.monotonic() < deadline:
        page.keyboard.press(key)
        time.sleep(0.05)
    page.keyboard.press("Enter")
    while state(page).get("screen") == "trial" and state(page).get("trial_index") == index:
        assert time.monotonic() < deadline, f"trial {index} did not end"
        time.sleep(0.03)


def planned(site, pid):
    from studies.config import load_study

    return [t.trial_index for t in load_study(site / "study" / "study.yaml").trials(pid, 1)]


def data_files(data):
    """Every file of the data folder and its private folder (DATA.private)."""
    folders = (data, data.with_name(data.name + ".private"))
    return {p: p.read_bytes() for f in folders for p in sorted(f.rglob("*")) if p.is_file()
            and not p.name.endswith(".lock")}


def test_the_jzip_holds_the_study_properties_and_the_public_site_only(sites):
    site = sites / "jatos"
    info = json.loads((site / "site.json").read_text())
    archive = site / "affectlab_onlinetest.jzip"
    assert info["files"][archive.name] == hashlib.sha256(archive.read_bytes()).hexdigest()
    with zipfile.ZipFile(archive) as z:
        names = z.namelist()
        jas = json.loads(z.read("affectlab_onlinetest.jas"))
        page = z.read("affectlab_onlinetest/index.html").decode()
        conf = json.loads(z.read("affectlab_onlinetest/platform.json"))
        plan = json.loads(z.read(f"affectlab_onlinetest/plans/{SLOTS}.json"))
    assert jas["version"] == "3" and jas["data"]["dirName"] == "affectlab_onlinetest"
    assert [c["htmlFilePath"] for c in jas["data"]["componentList"]] == ["index.html"]
    assert jas["data"]["componentList"][0]["reloadable"] is True and jas["data"]["groupStudy"] is False
    assert jas["data"]["endRedirectUrl"] == "https://app.prolific.com/submissions/complete?cc=C0DE1234"
    assert all(n == "affectlab_onlinetest.jas" or n.startswith("affectlab_onlinetest/") for n in names)
    public = sorted(p.relative_to(site / "public").as_posix() for p in (site / "public").rglob("*") if p.is_file())
    assert sorted(n.split("/", 1)[1] for n in names if "/" in n) == public
    # the page loads JATOS's jatos.js beside it, all else by relative addresses; nothing of the study but public files
    assert '<script src="jatos.js"></script>' in page and 'src="/' not in page and 'href="/' not in page
    assert not [n for n in names if n.endswith((".mp4", "study.yaml", "manifest.json"))]
    assert {f"affectlab_onlinetest/study/{p}" for p in info["public"]} <= set(names)
    assert conf == {"format": "affectlab-platform/1", "platform": "jatos", "site": info["site_id"],
                    "study": "onlinetest", "slots": SLOTS, "post_url": None}
    assert plan["participant_id"] == f"P{SLOTS:03d}" and plan["slot"] == SLOTS and "class" not in json.dumps(plan)
    static = json.loads((sites / "static" / "public" / "platform.json").read_text())
    assert static["platform"] == "static" and static["site"] != conf["site"] and static["slots"] == SLOTS
    assert "Content-Security-Policy" in (sites / "static" / "public" / "index.html").read_text()


@pytest.mark.parametrize("args, expected", [
    (["--platform", "static", "--slots", "0"], "--slots: must be a whole number from 1 to 5000; got 0"),
    (["--platform", "static", "--post-url", "http://example.org/in"], "--post-url: must be an https:// address"),
    (["--platform", "jatos", "--post-url", "https://example.org/in"], "--post-url: only for --platform static"),
    (["--slots", "3"], "--slots, --post-url: only for --platform jatos or static"),
    (["--platform", "static", "--completion-code", "C0DE"], "--completion-code: only for --platform jatos")])
def test_build_refuses_options_of_another_platform_in_one_line(sites, tmp_path, args, expected):
    proc = run_cli("online", "build", sites / "study", "-o", tmp_path / "site", *args)
    assert proc.returncode == 2 and expected in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "site").exists()


def test_a_static_page_may_post_only_to_its_results_address():
    from studies.online.serverless import page_html
    from studies.online.site import page_files

    page = page_html(page_files()["index.html"].read_text(), "static", "https://lab.example.org/results")
    assert "connect-src 'self' https://lab.example.org;" in page and "jatos.js" not in page


@pytest.mark.skipif(not CHROMIUM.exists(), reason=f"Debian's chromium is not installed at {CHROMIUM}")
@pytest.mark.slow
def test_static_and_jatos_sessions_import_into_one_data_folder_that_analyze_reads(sites, browser, tmp_path):
    from consent.registry import StudyRegistry

    data, key = tmp_path / "additivity-data", tmp_path / "identity.key"
    # the static site: the participant downloads the results file at the end
    s, context, page, server = run_session(browser, sites / "static", {"id": "static-1", "n": 2}, reload_after=3)
    assert s["participant_id"] == "P002" and s["finished"] and s["attempt"] == 2
    with page.expect_download() as download:
        page.click("a.affectlab-download")
    results = tmp_path / download.value.suggested_filename
    download.value.save_as(results)
    context.close()
    server.stop()
    assert results.name.startswith("pilot-P002-") and results.suffix == ".jsonl"
    proc = run_cli("online", "import", results, "-o", data, "--study", sites / "static", "--key-file", key)
    assert proc.returncode == 0, proc.stderr
    assert f"imported {len(planned(sites / 'static', 'P002'))} trial(s) of P002" in proc.stdout
    assert "completed: P002" in proc.stdout
    again = run_cli("online", "import", results, "-o", data, "--study", sites / "static", "--key-file", key)
    assert again.returncode == 0 and again.stdout.startswith(f"nothing new in {results}"), again.stdout
    proc = run_cli("additivity", "analyze", data, "-o", tmp_path / "report")
    assert proc.returncode == 0, proc.stderr
    assert "analysed 1 of 1 participants" in proc.stdout, proc.stdout
    static_data = data
    data = tmp_path / "data"

    # JATOS: the page appends each record to the component's result data; JATOS's results archive holds it
    s, context, page, server = run_session(browser, sites / "jatos", PROLIFIC, jatos=True)
    assert s["participant_id"] == "P003"                 # no n=: ((studyResultId 7 - 1) mod 4) + 1
    jatos = page.evaluate("() => ({ data: jatos.data, ended: jatos.ended })")
    context.close()
    server.stop()
    assert jatos["ended"][0] is True
    archive = tmp_path / "jatos_results.jrzip"
    with zipfile.ZipFile(archive, "w") as z:
        z.writestr("study_result_7/comp-result_9/data.txt", jatos["data"])
        z.writestr("metadata.json", json.dumps({"apiVersion": "1.0.0", "data": []}))
    proc = run_cli("online", "import", archive, "-o", data, "--study", sites / "jatos", "--key-file", key)
    assert proc.returncode == 0 and "of P003" in proc.stdout, proc.stderr

    assert StudyRegistry(static_data, None, key, study="pilot").identities.load()["P002"]["platform_id"] == "static-1"
    assert StudyRegistry(data, None, key, study="onlinetest").identities.load()["P003"]["platform_id"] == \
        PROLIFIC["PROLIFIC_PID"]
    written = {**data_files(static_data), **data_files(data)}
    assert any(".private" in str(p) for p in written)
    # the platform ids only in the identity store, encrypted: in no file in clear, private or not
    assert not [p for p, b in written.items() if PROLIFIC["PROLIFIC_PID"].encode() in b or b"static-1" in b]
    from studies.datafiles import read_rows

    for pid, folder, site in (("P002", static_data, "static"), ("P003", data, "jatos")):
        tsv = next(folder.glob(f"sub-{pid}/ses-1/beh/*_beh.tsv"))
        rows = read_rows(tsv)
        assert sorted(int(r["trial_index"]) for r in rows) == planned(sites / site, pid)    # each once
        assert {r["attempt"] for r in rows} == ({"1", "2"} if site == "static" else {"1"})
        header = json.loads(tsv.with_suffix(".json").read_text())["SessionInfo"]
        assert header["online"]["server"].startswith("affectlab online import") and header["completed_utc"]

    # tampered: an answer outside the study's choices, then a record of another build: one line, nothing written
    lines = jatos["data"].splitlines()
    k = next(i for i, line in enumerate(lines) if '"kind":"trial"' in line and '"response":"' in line)
    bad = tmp_path / "tampered.txt"
    bad.write_text("\n".join(lines[:k] + [lines[k].replace('"response":"', '"response":"x', 1)]
                             + lines[k + 1:]) + "\n")
    before = data_files(data)
    proc = run_cli("online", "import", bad, "-o", data, "--study", sites / "jatos", "--key-file", key)
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
    assert f"{bad}:{k + 1}: trial " in proc.stderr and "response: must be one of" in proc.stderr
    other = tmp_path / "other.txt"
    other.write_text(jatos["data"].replace(json.loads(lines[0])["site"], "0" * 32))
    proc = run_cli("online", "import", other, "-o", data, "--study", sites / "jatos", "--key-file", key)
    assert proc.returncode == 2 and f"{other}:1: site: these results come from another build" in proc.stderr
    assert data_files(data) == before


def test_import_refuses_a_damaged_or_hostile_file_in_one_line_and_writes_nothing(sites, tmp_path):
    from consent.registry import GENDERS

    site = sites / "jatos"
    conf = json.loads((site / "public" / "platform.json").read_text())
    plan = json.loads((site / "public" / "plans" / "1.json").read_text())
    info = json.loads((site / "public" / "study.json").read_text())
    first = plan["trials"][0]
    base = {"format": "affectlab-online-record/1", "site": conf["site"], "slot": 1, "run": "ab" * 16, "attempt": 1,
            "saved_utc": "2026-12-20T07:00:00.250Z"}
    consent = {**base, "kind": "consent", "platform": "id", "platform_id": "pool-7", "agreed": True,
               "fields": {"gender": GENDERS[0], "age": 30}, "consent_form_version": info["consent_form_version"],
               "browser": {"refresh_hz": 60, "width": 1280, "height": 800, "device_pixel_ratio": 1,
                           "user_agent": "test", "touch": False, "mobile": False}}
    choice = first["question"]["choices"][0]
    trial = {**base, "kind": "trial", "trial_index": first["trial_index"],
             "row": {"response": choice["label"], "response_key": choice["key"], "response_source": "keyboard",
                     "rt_s": 1.25}}
    data, key = tmp_path / "data", tmp_path / "key"

    def write(name, *records, raw=""):
        path = tmp_path / name
        path.write_text("".join(json.dumps(r) + "\n" for r in records) + raw)
        return path

    def refused(path, expected):
        before = data_files(data) if data.exists() else {}
        proc = run_cli("online", "import", path, "-o", data, "--study", site, "--key-file", key)
        assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1, proc.stderr
        assert expected in proc.stderr and "Traceback" not in proc.stderr, proc.stderr
        assert (data_files(data) if data.exists() else {}) == before

    good = write("good.txt", consent, trial)
    refused(write("cut.txt", consent, trial, raw='{"format": "affectlab-online-record/1", "kind": "tri'),
            f"{tmp_path / 'cut.txt'}:3: not a JSON record")
    refused(write("nan.txt", consent, raw=json.dumps(trial).replace("1.25", "NaN")),
            f"{tmp_path / 'nan.txt'}:2: not a JSON record (NaN is not a number JSON allows)")
    refused(write("extra.txt", consent, {**trial, "row": {**trial["row"], "class": "happy"}}),
            f"{tmp_path / 'extra.txt'}:2: row.class: Extra inputs are not permitted")
    refused(write("orphan.txt", trial), "orphan.txt:1: run: a trial record of a run whose consent is not")
    refused(write("script.txt", {**consent, "platform_id": "<script>"}), "script.txt:1: platform_id: must be")
    assert not data.exists()
    proc = run_cli("online", "import", good, "-o", data, "--study", site, "--key-file", key)
    assert proc.returncode == 0 and proc.stdout.startswith("imported 1 trial(s) of P001"), proc.stderr
    from filelock import FileLock

    with FileLock(str(tmp_path / "data.private" / "online.lock")):     # what a running 'online serve' holds
        refused(good, f"-o {data}: is served by 'affectlab online serve' now")
    refused(write("two.txt", {**consent, "run": "cd" * 16, "platform_id": "pool-8"}),
            "two.txt:1: slot 1: participant P001 is another participant's already")
    refused(write("changed.txt", consent, {**trial, "row": {**trial["row"], "rt_s": 2.0, "response": first[
        "question"]["choices"][1]["label"], "response_key": first["question"]["choices"][1]["key"]}}),
        f"changed.txt:2: trial {first['trial_index']} of P001 is stored with another answer")
