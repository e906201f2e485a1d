#!/bin/sh
# One trajectory per joint (the report's §5, issue 19): the anemone's tentacles sway from their
# middle while their tips curl round on their own, carried by the sway; a current of start times
# runs across the crown. 2 strokes, 2 clicks.
# Usage: make.sh [OUT_FOLDER] (default: here); POLYP_CLI names polyp-cli if it is not on PATH.
set -e
cli=${POLYP_CLI:-polyp-cli}
strokes=$(dirname "$0")/../strokes
out=${1:-$(dirname "$0")}/curl.polyp

"$cli" demo anemone -o "$out"
# Stroke 1: tentacle_0's joint 10 swept across (drawn across the tentacle, it bends it).
"$cli" stroke "$out" --part tentacle_0 --effector 10 --input "$strokes/curl_sway.json" --deform bend -o "$out"
# Stroke 2: a loop drawn from the tip, further out than joint 10: the tip's own trajectory, on top
# of the sway (in the window, any stroke from a joint past the effector is one).
"$cli" stroke "$out" --part tentacle_0 --effector 20 --pivot 10 --input "$strokes/curl_tip.json" --loop closed -o "$out"
# Click 1: To Siblings (the sway and the curl, scaled to each tentacle).
"$cli" paste "$out" --from tentacle_0 --to-siblings -o "$out"
# Click 2: a seamless loop.
"$cli" loop "$out" --auto -o "$out"
