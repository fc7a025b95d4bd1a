"""Every report's display timing says which sessions ran online, on which browsers,
devices, windows and refresh rates (analysis.display_timing), from the ``online`` entry
the online server writes into each session header; a lab-only folder's page is unchanged."""
import pandas as pd

from analysis.display_timing import TIMING_COLUMNS, add_timing, browser_name, session_timing
from analysis.htmlreport import HtmlReport

FIREFOX = "Mozilla/5.0 (Windows NT 10.0; Win64; x64; rv:128.0) Gecko/20100101 Firefox/128.0"
IPHONE = ("Mozilla/5.0 (iPhone; CPU iPhone OS 17_4 like Mac OS X) AppleWebKit/605.1.15 (KHTML, like Gecko) "
          "Version/17.4 Mobile/15E148 Safari/604.1")


def header(session, *, online=None, hz=60.0):
    info = {"session": session, "screen": {"measured_frame_rate_hz": hz, "nominal_frame_rate_hz": 60.0},
            "clock": {"keyboard_backend": "ptb"} if online is None else {"page": "performance.now()"},
            "timing_warnings": []}
    if online is not None:
        info["online"] = {"platform": "prolific", "server": "affectlab online serve", "browser": online}
    return info


def rows(n=3):
    return pd.DataFrame({"dropped_frames": [0] * n, "repeated_frames": [0] * n, "rt_s": [1.5] * n,
                         "frame_interval_mean_ms": [16.7] * n, "timed_out": ["false"] * n})


def test_browser_names_come_from_the_user_agent():
    assert browser_name(FIREFOX) == "Firefox 128, Windows 10, desktop"
    assert browser_name(IPHONE) == "Mobile Safari 17, iOS 17, iPhone"
    assert browser_name("<script>alert(1)</script>") == "unknown"


def test_a_mixed_folder_says_which_sessions_were_online_and_where(tmp_path):
    lab = session_timing("P001", header(1), rows())
    firefox = session_timing("P002", header(1, online={"user_agent": FIREFOX, "width": 1280, "height": 800,
                                                          "device_pixel_ratio": 2, "touch": False, "mobile": False},
                                            hz=143.9), rows())
    phone = session_timing("P003", header(1, online={"user_agent": IPHONE + "<b>", "width": 390, "height": 844,
                                                        "device_pixel_ratio": 3, "touch": True, "mobile": True}),
                           rows())
    assert (lab["setting"], lab["browser"], lab["window"], lab["keyboard_backend"]) == ("lab", "", "", "ptb")
    assert (firefox["setting"], firefox["browser"], firefox["window"]) == \
        ("online (prolific)", "Firefox 128, Windows 10, desktop", "1280×800 px ×2")
    assert firefox["keyboard_backend"] == "browser events" and phone["browser"].endswith("iPhone (touch)")
    report = HtmlReport("timing", synthetic=False)
    add_timing(report, pd.DataFrame([lab, firefox, phone], columns=TIMING_COLUMNS), tmp_path, synthetic=False)
    page = report.write(tmp_path / "report.html").read_text(encoding="utf-8")
    assert "2 of 3 sessions online: online (prolific) (2); browsers: " in page
    assert "Firefox 128, Windows 10, desktop (1)" in page and "their refresh 60.0–143.9 Hz" in page
    assert "390×844 px ×3" in page and "<b>" not in page
    table = pd.read_csv(tmp_path / "display_timing.csv", keep_default_na=False)
    assert list(table["setting"]) == ["lab", "online (prolific)", "online (prolific)"]


def test_a_lab_only_page_has_no_online_columns(tmp_path):
    report = HtmlReport("timing", synthetic=False)
    add_timing(report, pd.DataFrame([session_timing("P001", header(1), rows())], columns=TIMING_COLUMNS), tmp_path,
               synthetic=False)
    page = report.write(tmp_path / "report.html").read_text(encoding="utf-8")
    assert "sessions online" not in page and ">Browser<" not in page and ">Setting<" not in page
    assert "setting" in pd.read_csv(tmp_path / "display_timing.csv").columns   # the CSV keeps every column
