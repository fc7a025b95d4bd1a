#!/usr/bin/env bash
# Rebuild the expert editor's browser libraries in studies/editor/static/vendor from the
# npm registry (pinned versions), with their licences. The built files are committed, so
# neither setup nor the tests need npm; run this only to change a version.
set -euo pipefail
THREE=0.187.0
UPLOT=1.6.32
ESBUILD=0.28.2
cd "$(dirname "$0")/.."
OUT=studies/editor/static/vendor
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
cp studies/editor/assets/three-entry.js "$WORK/"
(cd "$WORK" && npm init -y >/dev/null &&
 npm install --no-audit --no-fund --silent "three@$THREE" "uplot@$UPLOT" "esbuild@$ESBUILD")
"$WORK/node_modules/.bin/esbuild" "$WORK/three-entry.js" --bundle --minify --format=esm \
    --legal-comments=none --outfile="$OUT/three.bundle.min.js"
cp "$WORK/node_modules/three/LICENSE" "$OUT/three.LICENSE.txt"
cp "$WORK/node_modules/uplot/dist/uPlot.iife.min.js" "$OUT/uPlot.iife.min.js"
cp "$WORK/node_modules/uplot/dist/uPlot.min.css" "$OUT/uPlot.min.css"
cp "$WORK/node_modules/uplot/LICENSE" "$OUT/uPlot.LICENSE.txt"
printf 'three %s (bundle of studies/editor/assets/three-entry.js, esbuild %s)\nuplot %s\n' \
    "$THREE" "$ESBUILD" "$UPLOT" > "$OUT/VERSIONS.txt"
ls -l "$OUT"
