#!/bin/sh
# Figure 47/53 of the report: the body bends and its tentacles follow by hierarchical velocity
# skinning alone: they have no stroke of their own. 1 stroke, 1 click.
# Usage: make.sh [OUT_FOLDER] (default: here); POLYP_CLI names polyp-cli if it is not on PATH.
set -e
cli=${POLYP_CLI:-polyp-cli}
strokes=$(dirname "$0")/../strokes
out=${1:-$(dirname "$0")}/parent_skinning.polyp

"$cli" demo test2 -o "$out"
# Stroke 1: the body bent to one side and back, drawn from its joint 15.
"$cli" stroke "$out" --part body --effector 15 --input "$strokes/body_sway.json" -o "$out"
# Click 1: a seamless loop. Secondary motion is on by default: the tentacles trail and whip.
"$cli" loop "$out" --auto -o "$out"
