#!/usr/bin/env bash
# Rebuild the online study page's browser libraries in studies/online/web/vendor from the
# npm registry (pinned versions): jsPsych and the plugins the page uses, each package's
# browser build as published, with the licences. The built files are committed, so neither
# setup nor the tests need npm; run this only to change a version.
#
# The jsPsych packages declare "license": "MIT" but ship no licence file; the text is the
# jsPsych repository's license.txt (all its packages), kept in scripts/online_assets/.
# jsPsych's browser build bundles auto-bind, random-words and seedrandom, the browser
# check's bundles detect-browser: their licences are copied from their own packages.
set -euo pipefail
JSPSYCH=8.3.0
PLUGINS=(
    browser-check@2.1.0
    call-function@2.1.0
    fullscreen@2.1.0
    html-button-response@2.1.0
    html-slider-response@2.1.0
    survey-html-form@2.1.0
    survey-likert@2.2.0
    survey-multi-choice@2.2.1
    survey-text@2.1.1
)
cd "$(dirname "$0")/.."
OUT=studies/online/web/vendor
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
(cd "$WORK" && npm init -y >/dev/null &&
 npm install --no-audit --no-fund --silent "jspsych@$JSPSYCH" "${PLUGINS[@]/#/@jspsych/plugin-}")
M="$WORK/node_modules"
licence_of() {  # the package's declared licence, which must be MIT (the licence text copied)
    node -e 'const p = require(process.argv[1]); if (p.license !== "MIT") { console.error(p.name + ": licence " + p.license + ", not MIT"); process.exit(1) } console.log(p.license)' "$1/package.json"
}
rm -rf "$OUT"
mkdir -p "$OUT"
licence_of "$M/jspsych" >/dev/null
# each browser build ends with a sourceMappingURL to a CDN: dropped (no map is vendored, and the
# page names no other origin)
strip_map() { sed '/^\/\/# sourceMappingURL=/d' "$1" > "$2"; }
strip_map "$M/jspsych/dist/index.browser.min.js" "$OUT/jspsych.min.js"
# its Open Sans faces are embedded as data: URLs, which the page's CSP (default-src 'self')
# refuses: left out (app.css sets the font), and nothing else of the file may load a URL
node -e '
const fs = require("fs");
const css = fs.readFileSync(process.argv[1], "utf8")
    .replace(/\/\*[^*]*\*+(?:[^/*][^*]*\*+)*\/\s*@font-face\s*\{[^}]*\}\s*/g, "")
    .replace(/@font-face\s*\{[^}]*\}\s*/g, "");
if (/url\(|@import/.test(css)) { console.error("jspsych.css still loads a URL"); process.exit(1) }
fs.writeFileSync(process.argv[2], css);' "$M/jspsych/css/jspsych.css" "$OUT/jspsych.css"
cp scripts/online_assets/jsPsych.license.txt "$OUT/jspsych.LICENSE.txt"
{
    printf 'jspsych %s (dist/index.browser.min.js without its sourceMappingURL; css/jspsych.css without its embedded Open Sans @font-face rules), MIT: jspsych.LICENSE.txt\n' "$JSPSYCH"
    for spec in "${PLUGINS[@]}"; do
        name="${spec%@*}" version="${spec#*@}"
        licence_of "$M/@jspsych/plugin-$name" >/dev/null
        strip_map "$M/@jspsych/plugin-$name/dist/index.browser.min.js" "$OUT/plugin-$name.min.js"
        printf '@jspsych/plugin-%s %s (dist/index.browser.min.js as plugin-%s.min.js, without its sourceMappingURL), MIT: jspsych.LICENSE.txt\n' \
            "$name" "$version" "$name"
    done
    for dep in auto-bind random-words seedrandom detect-browser; do
        version="$(node -p 'require(process.argv[1]).version' "$M/$dep/package.json")"
        licence="$(licence_of "$M/$dep")"
        if [ -f "$M/$dep/LICENSE" ]; then cp "$M/$dep/LICENSE" "$OUT/$dep.LICENSE.txt"
        elif [ -f "$M/$dep/license" ]; then cp "$M/$dep/license" "$OUT/$dep.LICENSE.txt"
        else sed -n '1,/^\*\//p' "$M/$dep/$dep.js" | sed '1d;$d' > "$OUT/$dep.LICENSE.txt"   # its source's header
        fi
        printf '%s %s (bundled in %s), %s: %s.LICENSE.txt\n' "$dep" "$version" \
            "$([ "$dep" = detect-browser ] && echo plugin-browser-check.min.js || echo jspsych.min.js)" \
            "$licence" "$dep"
    done
} > "$OUT/VERSIONS.txt"
ls -l "$OUT"
