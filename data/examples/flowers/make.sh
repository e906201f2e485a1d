#!/bin/sh
# Figures 50/51 of the report: flowers that close at different times, the petals of each flower
# together: a group per flower, a group of the flowers, random timing over the groups of groups.
# 1 stroke, 6 clicks (paste, three groups of petals and one of flowers, random timing, loop).
# Usage: make.sh [OUT_FOLDER] (default: here); POLYP_CLI names polyp-cli if it is not on PATH.
set -e
cli=${POLYP_CLI:-polyp-cli}
strokes=$(dirname "$0")/../strokes
out=${1:-$(dirname "$0")}/flowers.polyp

"$cli" demo flowers --count 3 -o "$out"
# Stroke 1: a petal closing over the flower's heart and opening again.
"$cli" stroke "$out" --part petal_0_6 --effector 15 --input "$strokes/petal_close.json" -o "$out"
# Click 1: Paste To Similar (every petal of every flower; stems and the bed are not similar).
"$cli" paste "$out" --from petal_0_6 --to-similar -o "$out"
# Clicks 2-4: select each flower's petals (lasso) and Group them.
for f in 0 1 2; do
  "$cli" group "$out" --name "flower_$f" --parts "$(seq -s, -f "petal_${f}_%g" 1 10)" -o "$out"
done
# Click 5: Group the three groups: a group of groups.
"$cli" group "$out" --name flowers --groups flower_0,flower_1,flower_2 -o "$out"
# Click 6: Random Time on the group of groups: each flower its own offset, its petals together.
"$cli" timing "$out" --group flowers --mode random --seed 3 -o "$out"
"$cli" loop "$out" --auto -o "$out"
