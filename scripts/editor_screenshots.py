"""Screenshots of the expert editor for docs/images (Debian's Chromium via Playwright).

    .venv/bin/python scripts/editor_screenshots.py

On the shared Bandai neutral average (the SYNTHETIC walker's cycle when the data are
absent): the instructions, and the editor during a theme with a few edits applied and
the left shoulder's two RBFs on the sliders; a stale second tab on the same expert, refused
with its message to reload. Also runs the aggregation of three constructed expert
sessions and keeps its Fig. 7.8.
"""
from __future__ import annotations

import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from editor_speed import neutral_file  # noqa: E402

from tests.browser_helpers import (VIEWPORT, EditorProcess, apply_edit, launch_chromium, open_editor,  # noqa: E402
                                   save_draft, wait_until)

IMAGES = ROOT / "docs" / "images"


def main():
    from playwright.sync_api import sync_playwright

    IMAGES.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as p:
        neutral, _ = neutral_file(Path(tmp))
        browser = launch_chromium(p)
        with EditorProcess(neutral, Path(tmp) / "sessions", expert="A07") as server:
            page = open_editor(browser, server.url)
            page.wait_for_timeout(400)
            page.screenshot(path=str(IMAGES / "editor_instructions.png"))
            page.click("#close-instructions")
            page.click("#finish")
            page.click("#finish-yes")
            wait_until(page, "() => window.affectlab.state().step !== 'practice'")
            labels = page.eval_on_selector_all("#joint-select option", "os => os.map(o => o.textContent)")
            pick = lambda start: next(t for t in labels if t.startswith(start))  # noqa: E731
            apply_edit(page, pick("Neck"), "flex", [(-9, 0.5, 0.5)])
            apply_edit(page, pick("Head"), "flex", [(-8, 0.5, 0.5)])
            apply_edit(page, pick("UpperArm_R") if any(t.startswith("UpperArm_R") for t in labels) else pick("RightArm"),
                 "flex", [(-6, 0.3, 0.1)])
            apply_edit(page, pick("UpperArm_L") if any(t.startswith("UpperArm_L") for t in labels) else pick("LeftArm"),
                 "flex", [(12, 0.25, 0.09), (-8, 0.7, 0.12)])
            wait_until(page, "() => document.getElementById('visibility').dataset.maxPx")
            page.wait_for_timeout(600)
            page.click("#play")
            page.screenshot(path=str(IMAGES / "editor.png"))
            page.close()
        stale_tab_demo(browser, neutral, Path(tmp))
        browser.close()
        aggregate_demo(neutral, Path(tmp))
    print(f"wrote {IMAGES / 'editor.png'}, {IMAGES / 'editor_instructions.png'}, {IMAGES / 'editor_stale_tab.png'} "
          f"and {IMAGES / 'fig_7_8_example.png'}")


def joint_label(page, *starts) -> str:
    """The joint list's label of the first joint whose name starts with one of ``starts``."""
    labels = page.eval_on_selector_all("#joint-select option", "os => os.map(o => o.textContent)")
    return next(t for start in starts for t in labels if t.startswith(start))


def stale_tab_demo(browser, neutral, tmp: Path):
    """Two tabs on expert A07: the second saves, the first (behind) is refused and says so."""
    context = browser.new_context(viewport=VIEWPORT)
    with EditorProcess(neutral, tmp / "stale_sessions", expert="A07") as server:
        tabs = []
        for _ in range(2):
            tab = context.new_page()
            tab.goto(server.url)
            wait_until(tab, "() => !!(window.affectlab && window.affectlab.ready) && window.affectlab.state().step")
            tab.click("#close-instructions")
            tabs.append(tab)
        stale, fresh = tabs
        apply_edit(fresh, joint_label(fresh, "Neck"), "flex", [(-9, 0.5, 0.5)])
        save_draft(fresh, "practice")
        stale.click("#play")
        apply_edit(stale, joint_label(stale, "UpperArm_L", "LeftArm"), "flex", [(12, 0.25, 0.09)])
        wait_until(stale, "() => window.affectlab.state().stale")
        stale.wait_for_timeout(600)
        stale.screenshot(path=str(IMAGES / "editor_stale_tab.png"))
    context.close()


def aggregate_demo(neutral, tmp: Path):
    """Three constructed experts (random edits of random body parts, seeded), aggregated."""
    import numpy as np

    from motion_core import read_bvh
    from motion_core.families import joint_map
    from motion_core.style.themes import anatomical_channels
    from studies.editor.aggregate import aggregate_sessions
    from studies.editor.schemas import FeatureSetModel
    from studies.editor.sessions import SessionStore

    clip = read_bvh(neutral)
    jm, axes = joint_map(clip.skeleton), anatomical_channels(clip)
    joints = [clip.skeleton.names[j] for j in jm.joints.values() if clip.skeleton.names[j] in axes]
    store = SessionStore(tmp / "demo_sessions", neutral, [d for d in clip.dof_names if d.endswith("rotation")])
    rng = np.random.default_rng(7)
    for expert in ("A01", "A02", "A03"):
        session = store.open(expert)
        store.save(expert, "practice", FeatureSetModel(), finish=True)
        for theme in session.order:
            picked = rng.choice(joints, size=int(rng.integers(3, 8)), replace=False)
            features = [{"dof": axes[j][str(rng.choice(["flex", "abd"]))],
                         "rbfs": [{"alpha": float(rng.normal(0, 8)), "mu": float(rng.uniform(0, 1)),
                                   "sigma2": float(rng.uniform(0.05, 0.5)) ** 2}]} for j in picked]
            unique = list({f["dof"]: f for f in features}.values())
            store.save(expert, theme, FeatureSetModel(features=unique), finish=True)
    result = aggregate_sessions(tmp / "demo_sessions", tmp / "demo_features")
    shutil.copy(tmp / "demo_features" / "fig_7_8_body_parts.png", IMAGES / "fig_7_8_example.png")
    return result


if __name__ == "__main__":
    main()
