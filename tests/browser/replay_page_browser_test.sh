#!/usr/bin/env bash
# The replay page in a real browser: runs the demo scenario with --html, opens the page in
# headless Chromium from a file:// URL with #selftest (the page then plays to the end the way
# its play button does, moves the slider, and writes what it saw into the DOM; see
# executive/replay/replay.js), and checks the verdict: WebGL drew, the page played to the end,
# the slider moved the robot and recoloured the tree's nodes, no script error or console
# error. Saves a screenshot next to the page.
#
# Usage: replay_page_browser_test.sh PABT SCENARIO OUT_DIR
# Exit 0 pass, 1 fail, 77 (CTest's skip) when Chromium is not installed and
# PABT_REQUIRE_BROWSER is unset (CI sets it, so there a missing browser fails).
set -euo pipefail
pabt=$1 scenario=$2 out=$3
browser=$(command -v chromium || command -v chromium-browser || true)
if [[ -z $browser ]]; then
  echo "chromium is not installed (Debian package 'chromium')"
  [[ -n ${PABT_REQUIRE_BROWSER:-} ]] && exit 1
  exit 77
fi
rm -rf "$out"
mkdir -p "$out"
"$pabt" run "$scenario" --html "$out/run.html" --quiet
# A profile of its own, so parallel runs and the user's browser never share one; software
# WebGL (SwiftShader), since CI has no GPU.
timeout 300 "$browser" --headless --no-sandbox --no-first-run --user-data-dir="$out/profile" \
  --use-angle=swiftshader --enable-unsafe-swiftshader --window-size=1600,1000 \
  --enable-logging=stderr --v=0 --screenshot="$out/run.png" --dump-dom \
  "file://$(cd "$out" && pwd)/run.html#selftest" >"$out/dom.html" 2>"$out/browser.log" || {
  echo "chromium failed:"
  tail -20 "$out/browser.log"
  exit 1
}
pattern='SELFTEST (PASS|FAIL) [{][^<]*'
verdict=$(grep -oE "$pattern" "$out/dom.html" || true)
echo "${verdict:-no self-test verdict in the DOM of the page}"
status=0
[[ $verdict == "SELFTEST PASS "* ]] || status=1
# Script errors the page's own hook could not see (a syntax error stops the hook with it).
if grep -E 'CONSOLE|Uncaught' "$out/browser.log" | grep -viE 'INFO|VERBOSE' >"$out/console_errors.txt"; then
  echo "console errors:"
  cat "$out/console_errors.txt"
  status=1
fi
if [[ ! -s $out/run.png ]]; then
  echo "no screenshot"
  status=1
else
  echo "screenshot: $out/run.png ($(stat -c %s "$out/run.png") bytes)"
fi
exit $status
