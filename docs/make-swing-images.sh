#!/usr/bin/env bash
# The before/after pair of docs/images/swing-before.png and swing-after.png (issue 29): the demo
# anemone's body swept 0.6 of its length across in 0.4 s and back, at mid-sweep (t = 0.2 s, the
# body straight and moving fastest), rendered by two builds of polyp-cli under Xvfb.
# Usage: docs/make-swing-images.sh BEFORE_CLI AFTER_CLI
#   BEFORE_CLI: a polyp-cli built from a93f025^ (f824fc3: the induced motion as a rigid lean), e.g.
#   git worktree add /tmp/before f824fc3 && cmake --preset dev -S /tmp/before -B /tmp/before/build/dev
#   && ninja -C /tmp/before/build/dev polyp-cli; AFTER_CLI: this build's.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -eq 2 ] || { echo "usage: $0 BEFORE_CLI AFTER_CLI" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The body's tip (joint 20, 60 units up) swept from x = −18 to 18 in 0.4 s (a stroke in the part's frame).
python3 - "$work/sweep.json" <<'PY'
import json, sys
samples = [[400.0 * k / 60, -18 + 36 * k / 60, 60.0, 0.0] for k in range(61)]
json.dump({"polyp_stroke": 1, "frame": "part", "samples": samples}, open(sys.argv[1], "w"))
PY
for side in before after; do
  cli=$1; [ $side = after ] && cli=$2
  "$cli" demo anemone -o "$work/$side.polyp" >/dev/null
  "$cli" stroke "$work/$side.polyp" --part body --effector 20 --input "$work/sweep.json" -o "$work/$side.polyp"
  xvfb-run -a -s "-screen 0 1600x1000x24" "$cli" render "$work/$side.polyp" -o "$work/$side" --frames 6:6 \
    --size 480x360 >/dev/null
  cp "$work/$side/frame_0006.png" "docs/images/swing-$side.png"
done
echo "wrote docs/images/swing-before.png and swing-after.png"
