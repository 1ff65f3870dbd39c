#!/usr/bin/env bash
# Quick-start command 1: installs the missing Debian packages, builds pabt (Release) and runs
# the demo scenario headless, printing the outcome and writing its replay page (the world and
# the tree over time, one HTML file that opens offline) and the refined tree as DOT.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
"$root/scripts/install-deps.sh"
build=${PABT_BUILD_DIR:-build}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)" --target pabt
out=out/moving_obstacle
rm -rf "$out"
echo
"$build/executive/pabt" run scenarios/moving_obstacle.yaml --dot-dir "$out/dot" --svg \
  --trace "$out/trace.jsonl" --report "$out/report.json" --html "$out/run.html"
echo
echo "Watch the run: open $out/run.html in a browser (xdg-open $out/run.html): the robot,"
echo "the objects and the ball in 3D, the tree at each tick beside it, and the timeline of"
echo "actions, refinements and events; play, pause, or drag the time slider."
echo "The tree after each refinement is in $out/dot/ (DOT and SVG; the last one is the refined"
echo "tree). Open one with:  xdg-open $out/dot/*final.svg   or re-render:  dot -Tsvg FILE.dot -o FILE.svg"
