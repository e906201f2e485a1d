#!/bin/sh
# The euglena the report could not animate (its §5, issue 19): it swims round a loop, its body
# sways and contracts, its flagellum beats with a wave running to its tip, and its nucleus and
# eyespot stay inside it. 2 strokes, 1 click, 1 tool use.
# Usage: make.sh [OUT_FOLDER] (default: here); POLYP_CLI names polyp-cli if it is not on PATH.
set -e
cli=${POLYP_CLI:-polyp-cli}
strokes=$(dirname "$0")/../strokes
out=${1:-$(dirname "$0")}/euglena.polyp

"$cli" demo euglena -o "$out"
# Stroke 1, with Translate: a loop drawn from the tail; the whole euglena swims along it.
"$cli" stroke "$out" --part body --translate --input "$strokes/euglena_swim.json" -o "$out"
# Stroke 2: a loop round the front, nearer and farther, with click 1 (Motion → Deform → Bend and
# stretch; drawn mostly across, it would only bend): the body sways and contracts.
"$cli" stroke "$out" --part body --effector 20 --input "$strokes/euglena_body.json" --loop closed --deform both -o "$out"
# Tool 1 (Wave): the flagellum beats, the wave growing toward its tip.
"$cli" wave "$out" --part flagellum --amplitude 30 --wavelength 0.6 --period 0.5 --decay 1.6 -o "$out"
"$cli" loop "$out" --length 4 -o "$out"
