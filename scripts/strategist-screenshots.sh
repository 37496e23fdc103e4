#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates docs/images/strategist-*.png: the real Strategist window under
# Xvfb, driven with xdotool the way a coach uses it (draw a first plan, save,
# crash, recover). Needs Xvfb, xdotool and ImageMagick's import.
#
#   scripts/strategist-screenshots.sh [BUILD_DIR]   (default: build)
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
app=$build/app/strategist/strategist
out=$root/docs/images
[ -x "$app" ] || { echo "no $app: build the strategist target first" >&2; exit 2; }

work=$(mktemp -d)
export DISPLAY=:97 XDG_CONFIG_HOME=$work/config XDG_DATA_HOME=$work/data
Xvfb "$DISPLAY" -screen 0 1600x1000x24 >/dev/null 2>&1 &
xvfb=$!
app_pid=
cleanup() {
    [ -n "$app_pid" ] && kill "$app_pid" 2>/dev/null || true
    kill "$xvfb" 2>/dev/null || true
    rm -rf "$work"
}
trap cleanup EXIT
sleep 2

start() {
    "$app" "$@" >/dev/null 2>&1 &
    app_pid=$!
    sleep 4
    xdotool mousemove 700 760 click 1 # focus (no window manager)
}
shot() { import -window root -crop 1400x900+0+0 +repage "$out/$1"; }

# The board of a 1400x900 window with the default dock layout (pixels).
L=287 T=137 CW=73.6 CH=61.3
rx() { awk -v r="$1" -v l=$L -v w=$CW 'BEGIN { printf "%d", l + ((r - 1) % 10 + 0.5) * w }'; }
ry() { awk -v r="$1" -v t=$T -v h=$CH 'BEGIN { printf "%d", t + (int((r - 1) / 10) + 0.5) * h }'; }
at() { xdotool mousemove "$(rx "$1")" "$(ry "$1")"; sleep 0.2; }
click_region() { at "$1"; xdotool click 1; sleep 0.3; }
# Press on the first region, pass through the others, release on the last.
drag_regions() {
    at "$1"; xdotool mousedown 1; shift
    for r in "$@"; do at "$r"; xdotool mousemove_relative 1 0; sleep 0.2; done
    xdotool mouseup 1; sleep 0.3
}
drag_xy() {
    xdotool mousemove "$1" "$2"; sleep 0.2; xdotool mousedown 1
    xdotool mousemove $((($1 + $3) / 2)) $((($2 + $4) / 2)); sleep 0.2
    xdotool mousemove "$3" "$4"; sleep 0.2; xdotool mousemove_relative 1 0; sleep 0.2
    xdotool mouseup 1; sleep 0.3
}
key() { xdotool key "$@"; sleep 0.3; }

start "$root/planbases/ssl-offense.planbase.xml"
shot strategist-browse.png

# A first plan: new planbase, new plan, name it.
key ctrl+n; sleep 0.5; xdotool type --delay 30 "Wing play"; key Return  # File ▸ New asks for the name
sleep 0.5; xdotool mousemove 700 760 click 1 # the window again has the keyboard
key ctrl+shift+n
xdotool mousemove 1267 116 click --repeat 3 1; key ctrl+a
xdotool type --delay 30 wing-pass; key Return
xdotool mousemove 1267 170 click 1
xdotool type --delay 15 "Winger carries the ball inside and passes to the striker, who shoots."
click_region 80
# Variant: ball carrier A in 23 24 33, B in 36 37 46 47, pass line free, opponents zone.
key c; click_region 24; key r; drag_regions 23 33
key p; click_region 36; key r; drag_regions 37 47 46
key l; drag_xy 507 311 728 371
key o; drag_regions 38 49
# Step 1: A dribbles to 34, B moves to 47 (caught half way).
key d; drag_xy 507 311 "$(rx 34)" "$(ry 34)"
key m; xdotool mousemove 728 371; sleep 0.2; xdotool mousedown 1
xdotool mousemove 760 390; sleep 0.2; at 47; sleep 0.3
shot strategist-draw-move.png
xdotool mouseup 1; sleep 0.5
# Step 2: A passes to B (caught before the release).
key ctrl+t; key s; at 34; xdotool mousedown 1; xdotool mousemove 620 360; sleep 0.2; at 47
xdotool mousemove_relative 2 0; sleep 0.3
shot strategist-draw-pass.png
xdotool mouseup 1; sleep 0.5
# Step 3: B shoots from 47 48 58; A is no longer needed.
key ctrl+t; key x; click_region 34
key r; click_region 47; drag_regions 48 58
key g; click_region 47
xdotool mousemove 640 660; sleep 0.5
shot strategist-plan-done.png
key ctrl+shift+s; sleep 1; key ctrl+a
xdotool type --delay 20 "$work/wing-pass.planbase.xml"; key Return; sleep 1

# Unsaved work, a crash, and the offer to recover it.
xdotool mousemove 640 660 click 1; key ctrl+m; sleep 6.5
kill -9 "$app_pid"; sleep 1
start
shot strategist-recovery.png

# Situation mode: a planbase and a situation from the command line, a robot
# dragged (a fresh data folder, so that nothing is offered for recovery).
kill -9 "$app_pid"; sleep 1
XDG_DATA_HOME=$work/data-situation start "$root/planbases/ssl-offense.planbase.xml" \
    "$root/planbases/situations/byline-cutback.situation.xml"
xdotool mousemove 850 301; sleep 0.3; xdotool mousedown 1
for i in 1 2 3 4 5 6; do xdotool mousemove $((850 + i * 12)) $((301 - i * 10)); sleep 0.1; done
sleep 0.3
shot strategist-situation.png
xdotool mouseup 1; sleep 0.3

# Live mode: a synthetic game from sc-loggen (built with the tests), 4 s in
# (Home, then four pages of 60 frames on the slider), the applicable plan
# selected in the Coach panel and drawn over the frame.
loggen=$build/tests/sc-loggen
if [ -x "$loggen" ]; then
    "$loggen" "$work/game.log" --seconds 26
    kill -9 "$app_pid"; sleep 1
    XDG_DATA_HOME=$work/data-live start "$root/planbases/ssl-offense.planbase.xml" "$work/game.log"
    xdotool mousemove 520 840 click 1; sleep 0.3; key Home
    for i in 1 2 3 4; do key Prior; done
    xdotool mousemove 1138 257 click 1; sleep 0.6; xdotool mousemove 700 650; sleep 0.3
    shot strategist-live.png
else
    echo "no $loggen: strategist-live.png not regenerated" >&2
fi
echo "wrote $out/strategist-*.png; the plan drawn is $work/wing-pass.planbase.xml (removed on exit)"
