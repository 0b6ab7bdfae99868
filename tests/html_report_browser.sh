#!/usr/bin/env bash
# CTest (label browser): the HTML report of a failing diff, loaded in headless Chromium
# through the DevTools protocol (tests/browser/check_html_page.py): no console errors, no
# uncaught exceptions, no failed loads, every thumbnail decodes (naturalWidth > 0, decode()
# resolves, the PNG is complete), as many <img> as the diff has compared layers x 3
# (reference, new, heat map). A full-page screenshot is saved as WORK_DIR/report.png.
# Negative self-checks: the same checker on damaged copies of the report (a thumbnail src
# to a missing file, a thumbnail that is not a PNG, one truncated, a script that throws and
# one that logs an error, a wrong expected image count) must report each problem, so the
# test cannot pass vacuously.
# Exit 77 (skipped, with the reason) without Chromium or Python 3.
# Usage: html_report_browser.sh PASSFORGE SOURCE_DIR WORK_DIR
set -euo pipefail
pf=$1 src=$2 work=$3
checker=$src/tests/browser/check_html_page.py

chromium=${PASSFORGE_CHROMIUM:-}
if [ -z "$chromium" ]; then
  for c in chromium chromium-browser; do
    if command -v "$c" > /dev/null; then chromium=$(command -v "$c"); break; fi
  done
fi
if [ -z "$chromium" ]; then
  echo "SKIPPED: no chromium on PATH (Debian package chromium: scripts/install-deps.sh --test;" \
       "or set PASSFORGE_CHROMIUM)"
  exit 77
fi
python=
for p in /usr/bin/python3 python3; do
  if command -v "$p" > /dev/null; then python=$(command -v "$p"); break; fi
done
if [ -z "$python" ]; then
  echo "SKIPPED: no python3 to drive the browser"
  exit 77
fi

fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
start=$(date +%s%N)

# Two small renders of the Cornell box that differ in the light's intensity.
small=(--resolution 48x36 --samples 1 --quiet --preview none)
"$pf" render "$src/examples/cornell.json" "${small[@]}" -o "$work/ref.exr"
"$pf" render "$src/examples/cornell.json" "${small[@]}" --set lights.ceiling.intensity=1.5 \
  -o "$work/new.exr"
set +e
"$pf" diff "$work/ref.exr" "$work/new.exr" --html "$work/report" --json "$work/diff.json" -q
rc=$?
set -e
[ $rc -eq 2 ] || fail "passforge diff exited $rc, expected 2 (a regression)"
[ -s "$work/report/index.html" ] || fail "no $work/report/index.html"

# Every compared (not skipped) layer has three thumbnails.
read -r layers images < <("$python" -c '
import json, sys
r = json.load(open(sys.argv[1]))
n = sum(1 for l in r["layers"] if l["status"] != "skipped")
print(len(r["layers"]), 3 * n)' "$work/diff.json")
[ "$images" -gt 0 ] || fail "the diff has no compared layers, so no thumbnails to check"
echo "diff: $layers layers, $images thumbnails expected"

# check PAGE EXPECTED_EXIT EXPECT_IMAGES [PATTERN...]: the checker exits EXPECTED_EXIT (0 clean,
# 10 problems; anything else is a broken harness) and its output matches every PATTERN.
check() {
  local page=$1 want=$2 count=$3 log=$work/check-$(basename "$(dirname "$1")").log
  shift 3
  set +e
  "$python" "$checker" --chromium "$chromium" "$page" --expect-images "$count" \
    ${screenshot:+--screenshot "$screenshot"} > "$log" 2>&1
  local got=$?
  set -e
  if [ $got -ne "$want" ]; then
    cat "$log"; fail "checker on $page exited $got, expected $want"
  fi
  for pattern in "$@"; do
    grep -Eq -- "$pattern" "$log" || { cat "$log"; fail "checker on $page: no line matching '$pattern'"; }
  done
  grep -E '^(PROBLEM|images checked|screenshot)' "$log" | sed "s|^|  $(basename "$(dirname "$page")"): |"
}

# The real report: clean, with its screenshot.
screenshot=$work/report.png check "$work/report/index.html" 0 "$images" \
  "^images checked: $images\$" "clean\$"
[ -s "$work/report.png" ] || fail "no screenshot"

# Damaged copies: each problem must be found.
thumbs=("$work"/report/thumbs/*.png)
[ ${#thumbs[@]} -ge 3 ] || fail "fewer than 3 thumbnails in $work/report/thumbs"
first=$(basename "${thumbs[0]}") second=$(basename "${thumbs[1]}") third=$(basename "${thumbs[2]}")
grep -q "src=\"thumbs/$first\"" "$work/report/index.html" || fail "index.html has no <img> for $first"

cp -r "$work/report" "$work/broken-images"
sed -i "s|src=\"thumbs/$first\"|src=\"thumbs/no-such-thumbnail.png\"|" "$work/broken-images/index.html"
printf 'not a PNG at all' > "$work/broken-images/thumbs/$second"
head -c "$(($(stat -c %s "${thumbs[2]}") / 2))" "${thumbs[2]}" > "$work/broken-images/thumbs/$third"
check "$work/broken-images/index.html" 10 "$images" \
  "^PROBLEM: load failed: .*/no-such-thumbnail\.png: net::ERR_FILE_NOT_FOUND" \
  "^PROBLEM: image does not decode: thumbs/no-such-thumbnail\.png: .*naturalWidth 0" \
  "^PROBLEM: image does not decode: thumbs/$second: .*naturalWidth 0" \
  "^PROBLEM: PNG incomplete or damaged: thumbs/$third: truncated"

cp -r "$work/report" "$work/broken-script"
sed -i 's|</body>|<script>passforgeNoSuchFunction();</script><script>console.error("deliberate error");</script></body>|' \
  "$work/broken-script/index.html"
check "$work/broken-script/index.html" 10 "$images" \
  "^PROBLEM: uncaught exception .*ReferenceError: passforgeNoSuchFunction is not defined" \
  "^PROBLEM: console\.error: deliberate error"

cp -r "$work/report" "$work/wrong-count"
check "$work/wrong-count/index.html" 10 $((images + 1)) \
  "^PROBLEM: $images images on the page, expected $((images + 1))\$"

echo "screenshot: $work/report.png"
echo "OK: the HTML report of a failing diff loads cleanly in $("$chromium" --version 2>/dev/null | head -1)" \
     "($(( ($(date +%s%N) - start) / 1000000 )) ms)"
