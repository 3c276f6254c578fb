#!/usr/bin/env bash
# The first start under a real window manager: with no saved settings, the window's frame,
# title bar included, lies inside the screen's work area. An offscreen window has no frame, so
# this starts the app on Xvfb with openbox and measures the frame the window manager drew.
#
# usage: first_start_frame.sh REDUNDANCY_LAB WIDTHxHEIGHT [SCALE [WIDGET_TESTS]]
# With WIDGET_TESTS, the FirstStart widget tests run in the same framed display instead of the
# app (offscreen they cannot: that platform's screen is smaller than the window's least size,
# and draws no frame); one of them skipping fails the run.
# Exits 77 (ctest's "skipped") when Xvfb, openbox or the X11 utilities are not installed.
set -euo pipefail
app=${1:?the redundancy-lab binary}
screen=${2:?the screen, e.g. 1280x800}
scale=${3:-1}
widget_tests=${4:-}
for tool in Xvfb openbox xwininfo xprop; do
  command -v "$tool" >/dev/null || { echo "skipped: $tool is not installed"; exit 77; }
done

work=$(mktemp -d)
pids=()
trap 'kill "${pids[@]}" 2>/dev/null || true; wait 2>/dev/null || true; rm -rf "$work"' EXIT

# Xvfb picks a free display and writes its number once it accepts clients.
Xvfb -displayfd 3 -screen 0 "${screen}x24" -nolisten tcp 3>"$work/display" 2>/dev/null &
pids+=($!)
for _ in $(seq 50); do [ -s "$work/display" ] && break; sleep 0.1; done
[ -s "$work/display" ] || { echo "Xvfb did not start"; exit 1; }
export DISPLAY=":$(cat "$work/display")"

HOME=$work openbox >/dev/null 2>&1 &
pids+=($!)
for _ in $(seq 50); do xprop -root _NET_SUPPORTING_WM_CHECK 2>/dev/null | grep -q window && break
  sleep 0.1; done

if [ -n "$widget_tests" ]; then
  HOME=$work XDG_CONFIG_HOME=$work/config QT_QPA_PLATFORM=xcb QT_SCALE_FACTOR=$scale \
    "$widget_tests" --gtest_filter='FirstStart.*' >"$work/tests.log" 2>&1 || {
    cat "$work/tests.log"
    exit 1
  }
  grep -E '^\[ +(OK|SKIPPED) +\]' "$work/tests.log"
  if grep -q '^\[  SKIPPED \]' "$work/tests.log"; then
    echo "a test skipped under the window manager"
    exit 1
  fi
  exit 0
fi

# A first start: no settings saved (they live under XDG_CONFIG_HOME).
HOME=$work XDG_CONFIG_HOME=$work/config QT_QPA_PLATFORM=xcb QT_SCALE_FACTOR=$scale \
  "$app" --paused >"$work/app.log" 2>&1 &
pids+=($!)

# The frame of the app's window: its client geometry widened by the frame extents, once the
# window manager has framed it and the app has fitted itself to the frame (the same for half a
# second).
frame() {
  local id=$1 info extents
  info=$(xwininfo -id "$id" 2>/dev/null) || return 1
  extents=$(xprop -id "$id" _NET_FRAME_EXTENTS 2>/dev/null | grep -oE '[0-9]+, [0-9]+, [0-9]+, [0-9]+') ||
    return 1
  local x y w h l r t b
  x=$(awk '/Absolute upper-left X/ {print $4}' <<<"$info")
  y=$(awk '/Absolute upper-left Y/ {print $4}' <<<"$info")
  w=$(awk '/^ *Width:/ {print $2}' <<<"$info")
  h=$(awk '/^ *Height:/ {print $2}' <<<"$info")
  IFS=', ' read -r l r t b <<<"$extents"
  echo "$((x - l)) $((y - t)) $((w + l + r)) $((h + t + b))"
}

id=""
last=""
steady=0
for _ in $(seq 250); do
  sleep 0.1
  if [ -z "$id" ]; then
    # The main window, by its class (Qt's client leader window has the same name).
    id=$(xwininfo -root -tree | awk '/"Redundancy Lab": \("redundancy-lab"/ {print $1}' | head -1 || true)
    continue
  fi
  now=$(frame "$id") || continue
  if [ "$now" = "$last" ]; then steady=$((steady + 1)); else steady=0; last=$now; fi
  [ "$steady" -ge 5 ] && break
done
[ -n "$id" ] || { echo "no window named Redundancy Lab appeared"; cat "$work/app.log"; exit 1; }
[ "$steady" -ge 5 ] || { echo "the window's frame was not measured or did not settle: '$last'"; exit 1; }

# The work area the window manager gives windows (the whole screen without panels), else the
# screen.
area=$(xprop -root _NET_WORKAREA | grep -oE '[0-9]+, [0-9]+, [0-9]+, [0-9]+' | head -1 || true)
[ -n "$area" ] || area="0, 0, ${screen%x*}, ${screen#*x}"
IFS=', ' read -r area_x area_y area_w area_h <<<"$area"
read -r fx fy fw fh <<<"$last"
echo "screen $screen at scale $scale: work area ${area_w}x${area_h}+${area_x}+${area_y}," \
  "window frame ${fw}x${fh}+${fx}+${fy}"
if [ "$fx" -lt "$area_x" ] || [ "$fy" -lt "$area_y" ] ||
  [ $((fx + fw)) -gt $((area_x + area_w)) ] || [ $((fy + fh)) -gt $((area_y + area_h)) ]; then
  echo "the frame does not fit the work area"
  exit 1
fi
