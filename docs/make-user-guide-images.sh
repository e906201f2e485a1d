#!/usr/bin/env bash
# Regenerates the pictures of docs/user-guide.md and the README's animated preview with the
# project's own programs (polyp-cli model, rig, render), under Xvfb. ffmpeg makes the GIF.
# Usage: docs/make-user-guide-images.sh [BUILD_DIR]   (default build/ci)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/ci}
cli=$build/app/cli/polyp-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
render() { xvfb-run -a -s "-screen 0 1600x1000x24" "$cli" render "$@"; }

# The animated demo anemone, as a looping GIF (the README's preview).
"$cli" demo anemone --animated -o "$work/anemone.polyp"
render "$work/anemone.polyp" -o docs/images/demo.gif --size 320x240 --fps 12

# A body and two tentacles painted (brush strokes in the view plane), rigged from the strokes.
cat > "$work/regions.json" <<'JSON'
{"polyp_regions": 1, "strokes": [
 {"points": [[0, 0], [0, 20], [0, 40]], "width": 24},
 {"points": [[2, 38], [9, 47], [16, 58]], "width": 7, "on_surface": true},
 {"points": [[-2, 38], [-9, 47], [-16, 58]], "width": 7, "on_surface": true}
]}
JSON
"$cli" model "$work/regions.json" -o "$work/rigged.polyp"
render "$work/rigged.polyp" -o "$work/rigged" --frames 0:0 --size 480x360
cp "$work/rigged/frame_0000.png" docs/images/rigged.png

# The three-level coral, animated, one frame.
"$cli" demo coral --animated -o "$work/coral.polyp"
render "$work/coral.polyp" -o "$work/coral" --frames 30:30 --size 480x360
cp "$work/coral/frame_0030.png" docs/images/coral.png
# Blender's textured creature (tests/fixtures/rigs) imported with its texture, one frame of its clip.
"$cli" import tests/fixtures/rigs/creature.glb -o "$work/textured.polyp"
render "$work/textured.polyp" -o "$work/textured" --frames 12:12 --size 400x300
cp "$work/textured/frame_0012.png" docs/images/textured.png
# The whole window in Animate mode at t = 1.3 s (the app's own screenshot option).
xvfb-run -a -s "-screen 0 1400x900x24" "$build/app/polyp" "$work/anemone.polyp" --time 1.3 \
  --screenshot docs/images/window.png --whole-window
echo "wrote docs/images/demo.gif, rigged.png, coral.png, textured.png, window.png"
