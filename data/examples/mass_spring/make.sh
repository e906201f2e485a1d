#!/bin/sh
# Figure 54 of the report: mass-spring secondary motion beside velocity skinning. The body of
# Test2 sways; the six tentacles of its inner ring are mass-spring chains, the outer rings keep
# velocity skinning: the same drive, two kinds of follow-through. 1 stroke, 3 clicks.
# Usage: make.sh [OUT_FOLDER] (default: here); POLYP_CLI names polyp-cli if it is not on PATH.
set -e
cli=${POLYP_CLI:-polyp-cli}
strokes=$(dirname "$0")/../strokes
out=${1:-$(dirname "$0")}/mass_spring.polyp

"$cli" demo test2 -o "$out"
# Stroke 1: the body bent to one side and back.
"$cli" stroke "$out" --part body --effector 15 --input "$strokes/body_sway.json" -o "$out"
# Click 1: a seamless loop (a mass-spring chain is simulated over the loop and baked).
"$cli" loop "$out" --auto -o "$out"
# Clicks 2-3: select the inner ring (lasso), Secondary → Mass-spring.
"$cli" set "$out" --part "$(seq -s, -f tentacle_%g 28 33)" model=mass_spring -o "$out"
