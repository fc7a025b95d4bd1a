#!/usr/bin/env bash
# Set up everything affectlab needs on a Debian machine:
#   1. Debian packages used by rendering and the tests (only when missing, only as root),
#   2. a virtual environment (default .venv) with a Python 3.10-3.12,
#   3. the package itself with its dependencies, test and docs extras.
# Safe to run again: each step checks before it acts.
set -euo pipefail
VENV="${1:-.venv}"
cd "$(dirname "$0")/.."

DEBIAN_PACKAGES=(
    xvfb                # virtual X server: PsychoPy windows in tests
    xauth               # xvfb-run needs it
    ffmpeg              # video encoding and decoding
    libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri libgles2  # pyrender offscreen through EGL
    libosmesa6          # OSMesa fallback
    libglu1-mesa        # PsychoPy / pyglet
    libxkbcommon-x11-0 libxcb-cursor0 libxcb-icccm4 libxcb-keysyms1 libxcb-shape0  # Qt under X
    libportaudio2 libasound2 libsndfile1  # PsychoPy's sound modules import these
    fonts-dejavu-core   # text in figures and stimuli
    r-base-core         # R: reference values of the analysis tests (tests/reference/*.R)
    r-cran-lme4         # lme4: the mixed models' reference values (tests/reference/additivity_lme4.R)
    chromium            # the browser Playwright drives in the editor tests (never 'playwright install')
)

missing=()
if command -v dpkg-query >/dev/null 2>&1; then
    for pkg in "${DEBIAN_PACKAGES[@]}"; do
        if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
            missing+=("$pkg")
        fi
    done
fi
if [ "${#missing[@]}" -gt 0 ]; then
    if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "setup: installing Debian packages: ${missing[*]}"
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq
        apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
    else
        echo "setup: warning: missing Debian packages (run as root to install): ${missing[*]}" >&2
    fi
fi

# The official BIDS validator (npm, 1.x) checks real session folders in the tests.
BIDS_VALIDATOR="bids-validator@1.15.0"
if ! command -v bids-validator >/dev/null 2>&1; then
    if [ "$(id -u)" -eq 0 ]; then
        if ! command -v npm >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1; then
            echo "setup: installing Debian packages: nodejs npm"
            DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
        fi
        echo "setup: installing $BIDS_VALIDATOR (npm)"
        npm install -g --silent --no-fund --no-audit "$BIDS_VALIDATOR" >/dev/null 2>&1 ||
            echo "setup: warning: could not install $BIDS_VALIDATOR; the BIDS test will be skipped" >&2
    else
        echo "setup: warning: bids-validator missing (run as root, or: npm install -g $BIDS_VALIDATOR)" >&2
    fi
fi

pick_python() {
    for candidate in python3.11 python3.12 python3.10 python3; do
        if command -v "$candidate" >/dev/null 2>&1 &&
           "$candidate" -c 'import sys; sys.exit(not ((3, 10) <= sys.version_info[:2] <= (3, 12)))' 2>/dev/null; then
            echo "$candidate"; return 0
        fi
    done
    return 1
}

if [ ! -x "$VENV/bin/python" ]; then
    PYTHON="$(pick_python)" || { echo "setup: error: need Python 3.10, 3.11 or 3.12" >&2; exit 1; }
    echo "setup: creating $VENV with $PYTHON"
    "$PYTHON" -m venv "$VENV"
fi

echo "setup: installing affectlab and its dependencies into $VENV"
# setuptools and wheel meeting [build-system]: the wheel builds offline (--no-build-isolation)
"$VENV/bin/python" -m pip install -q --upgrade pip "setuptools>=77" wheel >/dev/null
"$VENV/bin/python" -m pip install -q -e ".[test,docs]"
touch "$VENV/.affectlab-installed"
echo "setup: done"
