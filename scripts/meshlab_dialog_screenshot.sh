#!/bin/sh
# Grabs the filter's dialog in the MeshLab GUI on a 1366x768 virtual screen (Xvfb), to check
# that it fits a small laptop screen with its Apply button visible.
#
#   scripts/meshlab_dialog_screenshot.sh [OUT.png] [basic|all]
#
# Default: docs/images/meshlab_dialog.png, the basic filter. Opens samples/cube.ply in the
# GUI with the fresh plugin (private prefix, as scripts/meshlab_screenshot.sh), opens the
# filter through MeshLab's filter search (Ctrl+F, the filter's name, Enter) and grabs the
# screen. Needs xvfb, xauth, imagemagick (import) and xdotool.
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
build=${FEATURELINES_BUILD:-$root/build-plugin}
[ -f "$build/plugin/libfilter_featurelines.so" ] || build=$root/build
out=${1:-$root/docs/images/meshlab_dialog.png}
variant=${2:-basic}
# The filter search lists the basic filter first and the one with all parameters second.
case $variant in
  basic) downs="Down" ;;
  all) downs="Down Down" ;;
  *) echo "$0: the variant is basic or all, not '$variant'" >&2; exit 2 ;;
esac
for tool in xvfb-run import xdotool; do
  command -v "$tool" >/dev/null || { echo "$0: $tool is missing" >&2; exit 1; }
done
case $out in /*) ;; *) out=$PWD/$out ;; esac

prefix=$("$root/scripts/meshlab_prefix.sh" "$build/meshlab-prefix" \
  "$build/plugin/libfilter_featurelines.so")
work=$build/dialog_screenshot
mkdir -p "$work/config/VCG" "$(dirname "$out")"

XDG_CONFIG_HOME=$work/config FEATURELINES_GUI="$prefix/bin/meshlab" FEATURELINES_OUT="$out" \
FEATURELINES_WORK="$work" FEATURELINES_CLOUD="$root/samples/cube.ply" FEATURELINES_DOWNS="$downs" \
xvfb-run -a -s "-screen 0 1366x768x24" sh -c '
  "$FEATURELINES_GUI" "$FEATURELINES_CLOUD" > "$FEATURELINES_WORK/gui.log" 2>&1 &
  gui=$!
  sleep 4
  # There is no window manager: size the main window to the screen by hand.
  w=$(xdotool search --all --onlyvisible --pid $gui --name "^MeshLab" | head -n 1)
  xdotool windowmove "$w" 0 0 windowsize "$w" 1366 768
  sleep 1
  # MeshLab 2020.09 searches its filters with Ctrl+F; the arrow keys pick a match and
  # Enter opens its dialog.
  xdotool windowfocus "$w" key ctrl+f
  sleep 1
  xdotool type --delay 40 "Extract Feature Lines"
  sleep 1.5
  xdotool key $FEATURELINES_DOWNS
  sleep 0.3
  xdotool key Return
  sleep 3
  if ! kill -0 $gui 2>/dev/null; then echo "MeshLab exited early" >&2; exit 1; fi
  d=$(xdotool search --all --onlyvisible --pid $gui --name "^Extract Feature Lines" | head -n 1)
  [ -n "$d" ] || { echo "the filter dialog did not open" >&2; kill $gui; exit 1; }
  echo "dialog: $(xdotool getwindowname "$d"), $(xdotool getwindowgeometry "$d" | sed -n "s/ *Geometry: //p") on a 1366x768 screen"
  import -window root "$FEATURELINES_OUT"
  kill $gui
  wait $gui 2>/dev/null || true'
echo "wrote $out"
