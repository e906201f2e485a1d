#!/bin/sh
# Figure 46/52 of the report: a current runs through the anemone's tentacles.
# One stroke on a tentacle, Paste To Siblings, then a timing stroke across the crown: each
# tentacle starts its sway when the current reaches it. 2 strokes, 3 clicks.
# Usage: make.sh [OUT_FOLDER] (default: here); POLYP_CLI names polyp-cli if it is not on PATH.
set -e
cli=${POLYP_CLI:-polyp-cli}
strokes=$(dirname "$0")/../strokes
out=${1:-$(dirname "$0")}/current.polyp
tentacles=$(seq -s, -f tentacle_%g 1 63)

"$cli" demo anemone-study -o "$out"
# Stroke 1: a hair swept once across, drawn from its joint 10.
"$cli" stroke "$out" --part tentacle_1 --effector 10 --input "$strokes/hair_sway.json" -o "$out"
# Click 1: To Siblings (every tentacle gets the sway, scaled to its length).
"$cli" paste "$out" --from tentacle_1 --to-siblings -o "$out"
# Click 2 and stroke 2: the Stroke Timing tool, then the current drawn across the crown.
"$cli" timing "$out" --parts "$tentacles" --mode stroke --stroke "$strokes/current.json" -o "$out"
# Click 3: a seamless loop.
"$cli" loop "$out" --auto -o "$out"
