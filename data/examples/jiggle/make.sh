#!/bin/sh
# Figure 55 of the report: a jiggle drawn as several quick repetitions, and one cycle extracted
# from them (their average), so the loop is as even as the hand was quick. 1 stroke, 2 clicks.
# Usage: make.sh [OUT_FOLDER] (default: here); POLYP_CLI names polyp-cli if it is not on PATH.
set -e
cli=${POLYP_CLI:-polyp-cli}
strokes=$(dirname "$0")/../strokes
out=${1:-$(dirname "$0")}/jiggle.polyp

"$cli" demo pole -o "$out"
# Stroke 1, with click 1 (Motion processing → Extract one cycle): a branch jiggled five times.
"$cli" stroke "$out" --part branch_3 --effector 15 --input "$strokes/branch_jiggle.json" --cycles extract -o "$out"
# Click 2: a seamless loop.
"$cli" loop "$out" --auto -o "$out"
