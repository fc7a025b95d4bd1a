"""``affectlab online build``: the site folder of a built study (studies/online/site.py), its
refusals (a study without points files, a folder of other things, links), and the page's
own promises: every script and style from the page's origin, nothing inline, the vendored
libraries with their licences and pinned versions."""
from __future__ import annotations

import hashlib
import json
import re
import shutil
from html.parser import HTMLParser

import pytest

from motion_core.errors import ParameterError
from studies.online.site import FORMAT, build_site, page_files
from tests.conftest import ROOT, run_cli
from tests.online_helpers import make_online_study

WEB = ROOT / "studies" / "online" / "web"


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    return make_online_study(tmp_path_factory.mktemp("online") / "study")


@pytest.fixture(scope="module")
def site(study, tmp_path_factory):
    out = tmp_path_factory.mktemp("site") / "site"
    build_site(study, out)
    return out


def test_the_site_holds_the_page_the_study_and_a_manifest_of_every_file(site, study):
    info = json.loads((site / "site.json").read_text())
    assert info["format"] == FORMAT and info["platform"] == "self" and info["study_file"] == "study/study.yaml"
    assert info["study"]["name"] == "onlinetest" and re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", info["built_utc"])
    files = sorted(p.relative_to(site).as_posix() for p in site.rglob("*") if p.is_file() and p.name != "site.json")
    assert sorted(info["files"]) == files
    for rel, digest in info["files"].items():
        assert hashlib.sha256((site / rel).read_bytes()).hexdigest() == digest, rel
    assert {"index.html", "static/app.js", "static/app.css", "static/motion-player.js",
            "static/plugin-affectlab-motion.js", "static/vendor/jspsych.min.js"} <= set(files)
    for sid in ("neutral", "happy", "sad"):   # the MP4s stay for the server; only the points files are public
        assert (site / "study" / "stimuli" / f"{sid}.points.json").read_bytes() == \
            (study / "stimuli" / f"{sid}.points.json").read_bytes()
        assert (site / "study" / "stimuli" / f"{sid}.mp4").is_file()
    assert info["public"] == ["media/scale.png"] + [f"stimuli/{s}.points.json" for s in ("happy", "neutral", "sad")]
    assert (site / "study" / "media" / "scale.png").read_bytes() == (study / "media" / "scale.png").read_bytes()
    assert not any("data" in f.split("/")[1:2] for f in files)


def test_a_second_build_replaces_the_earlier_site(site, study, capsys):
    before = json.loads((site / "site.json").read_text())["built_utc"]
    (site / "static" / "app.js").write_text("changed")
    build_site(study, site)
    assert "replacing the earlier site" in capsys.readouterr().err
    assert (site / "static" / "app.js").read_bytes() == (WEB / "app.js").read_bytes()
    assert json.loads((site / "site.json").read_text())["built_utc"] >= before
    assert not list(site.parent.glob(f".{site.name}.*"))      # nothing left beside it


def test_refusals_say_what_to_do_in_one_line_and_change_nothing(study, tmp_path):
    # a study built before points files: how to rebuild
    old = tmp_path / "old"
    shutil.copytree(study, old)
    (old / "stimuli" / "sad.points.json").unlink()
    with pytest.raises(ParameterError, match=r"stimuli/sad.mp4 has no points file .*rebuild it") as exc:
        build_site(old, tmp_path / "site1")
    assert "\n" not in str(exc.value) and not (tmp_path / "site1").exists()
    # a folder of other things: refused through the CLI with exit 2, left as it was
    other = tmp_path / "other"
    other.mkdir()
    (other / "notes.txt").write_text("mine")
    proc = run_cli("online", "build", study, "-o", other)
    assert proc.returncode == 2 and "holds no earlier site (site.json)" in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and "Traceback" not in proc.stderr
    assert [p.name for p in other.iterdir()] == ["notes.txt"]
    # a link in the study is not followed
    linked = tmp_path / "linked"
    shutil.copytree(study, linked)
    (linked / "stimuli" / "happy.points.json").unlink()
    (linked / "stimuli" / "happy.points.json").symlink_to(study / "stimuli" / "happy.points.json")
    with pytest.raises(ParameterError, match="symbolic link"):
        build_site(linked, tmp_path / "site2")
    assert not (tmp_path / "site2").exists() and not list(tmp_path.glob(".site2.*"))
    # a platform there is none of, and a folder that is not a built study
    with pytest.raises(ParameterError, match=r"--platform: must be one of self, jatos, static; got 'pavlovia'"):
        build_site(study, tmp_path / "site3", platform="pavlovia")
    with pytest.raises(ParameterError, match="not a built study"):
        build_site(tmp_path / "other", tmp_path / "site4")


class _Page(HTMLParser):
    def __init__(self):
        super().__init__()
        self.scripts, self.styles, self.inline, self.attrs = [], [], [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "script":
            self.scripts.append(a.get("src"))
        if tag == "link" and a.get("rel") == "stylesheet":
            self.styles.append(a["href"])
        if tag == "style":
            self.inline.append(tag)
        self.attrs += [k for k in a if k == "style" or k.startswith("on")]

    def handle_data(self, data):
        if self.lasttag == "script" and data.strip():
            self.inline.append(data)


def test_every_script_and_style_comes_from_the_page_itself(site):
    page = _Page()
    page.feed((site / "index.html").read_text())
    assert page.scripts and all(s and s.startswith("/static/") for s in page.scripts)   # no inline script
    assert page.styles and all(s.startswith("/static/") for s in page.styles)
    assert not page.inline and not page.attrs
    for src in page.scripts + page.styles:
        assert (site / src.lstrip("/")).is_file(), src
    own = "".join((WEB / n).read_text() for n in ("app.js", "app.css", "index.html"))
    assert not re.search(r"https?://", own)                    # the page names no other origin
    css = (site / "static" / "vendor" / "jspsych.css").read_text()
    assert "url(" not in css and "@import" not in css          # nothing the CSS would load (no data: fonts)
    for js in (site / "static" / "vendor").glob("*.js"):
        assert "sourceMappingURL" not in js.read_text(), js.name


def test_the_vendored_libraries_are_pinned_with_their_licences():
    versions = (WEB / "vendor" / "VERSIONS.txt").read_text().splitlines()
    script = (ROOT / "scripts" / "build_online_assets.sh").read_text()
    assert re.search(r"^JSPSYCH=8\.\d+\.\d+$", script, re.M)
    pinned = re.findall(r"^    ([a-z-]+)@(2\.\d+\.\d+)$", script, re.M)
    assert pinned and all(f"@jspsych/plugin-{n} {v} " in "\n".join(versions) for n, v in pinned)
    for js in sorted((WEB / "vendor").glob("*.js")):
        line = next(v for v in versions if f"{js.name}" in v or v.startswith(js.stem.removesuffix(".min") + " "))
        licence = line.rsplit(": ", 1)[1]
        assert "MIT" in line and (WEB / "vendor" / licence).is_file(), line
        assert "Permission is hereby granted" in (WEB / "vendor" / licence).read_text()
    for dep in ("auto-bind", "random-words", "seedrandom", "detect-browser"):
        assert any(v.startswith(dep + " ") for v in versions) and (WEB / "vendor" / f"{dep}.LICENSE.txt").is_file()
    assert set(page_files()) >= {f"static/vendor/{p.name}" for p in (WEB / "vendor").iterdir()}
