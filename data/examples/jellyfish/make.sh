#!/bin/sh
# A jellyfish (issue 19): its bell contracts and dilates, keeping its volume, as it swims up and
# sinks, drifting; its tentacles undulate and trail behind the swim. 2 strokes, 1 tool use.
# Usage: make.sh [OUT_FOLDER] (default: here); POLYP_CLI names polyp-cli if it is not on PATH.
set -e
cli=${POLYP_CLI:-polyp-cli}
strokes=$(dirname "$0")/../strokes
out=${1:-$(dirname "$0")}/jellyfish.polyp

"$cli" demo jellyfish -o "$out"
# Stroke 1: up and down the bell's axis from its top, drawn once and mirrored back: drawn along
# the part, it stretches it (--deform auto): taller and narrower, then shorter and wider.
"$cli" stroke "$out" --part bell --effector 20 --input "$strokes/jellyfish_pulse.json" --loop pingpong -o "$out"
# Stroke 2, with Translate: a loop drawn from the bell's root, up while drifting and back down.
"$cli" stroke "$out" --part bell --translate --input "$strokes/jellyfish_swim.json" -o "$out"
# Tool 1 (Wave), on the eight tentacles: a slow undulation.
"$cli" wave "$out" --part tentacle_0,tentacle_1,tentacle_2,tentacle_3,tentacle_4,tentacle_5,tentacle_6,tentacle_7 \
  --amplitude 10 --wavelength 0.8 --period 2 -o "$out"
"$cli" loop "$out" --length 4 -o "$out"
