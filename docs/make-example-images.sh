#!/usr/bin/env bash
# Regenerates the pictures of docs/examples.md (a looping GIF of each example) and the previews
# File → Open Example shows (data/examples/<name>/preview.png), from the examples the build made
# (<build>/examples, by each data/examples/<name>/make.sh), under Xvfb. ffmpeg makes the GIFs.
# Usage: docs/make-example-images.sh [BUILD_DIR]   (default build/ci)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/ci}
cli=$build/app/cli/polyp-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
render() { xvfb-run -a -s "-screen 0 1600x1000x24" "$cli" render "$@"; }
mkdir -p docs/images/examples
for example in current parent_skinning flowers mass_spring jiggle euglena jellyfish curl; do
  project=$build/examples/$example.polyp
  # Up to 4 s of the loop, 12 frames a second, small enough to read on a page.
  render "$project" -o "docs/images/examples/$example.gif" --size 320x240 --fps 12 --frames 0:47
  render "$project" -o "$work/$example" --frames 12:12 --fps 12 --size 160x120
  cp "$work/$example/frame_0012.png" "data/examples/$example/preview.png"
done
