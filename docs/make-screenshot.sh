#!/usr/bin/env bash
# Regenerates docs/images/demo.png with the project's own programs: the demo anemone, a recorded-
# style stroke on the body and two on tentacles, rendered by `polyp --screenshot` under Xvfb.
# Usage: docs/make-screenshot.sh [BUILD_DIR]   (default build/ci)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/ci}
cli=$build/app/cli/polyp-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Strokes in each part's rest frame (+y along the part), t in ms.
python3 - "$work" <<'PY'
import json, math, sys
out = sys.argv[1]
def save(name, samples):
    json.dump({"polyp_stroke": 1, "frame": "part", "samples": samples}, open(f"{out}/{name}.json", "w"))
save("body", [[k * 25.0, 14.0 * k / 48, 56.0 - 5.0 * k / 48, 4.0 * k / 48] for k in range(49)])
save("sway", [[k * 20.0, 10.0 * math.sin(k * 0.1), 22.0, 4.0 * math.sin(k * 0.05)] for k in range(60)])
PY
"$cli" demo anemone -o "$work/a.polyp"
"$cli" stroke "$work/a.polyp" --part body --effector 15 --input "$work/body.json" -o "$work/a.polyp"
"$cli" stroke "$work/a.polyp" --part tentacle_2 --effector 15 --input "$work/sway.json" -o "$work/a.polyp"
"$cli" stroke "$work/a.polyp" --part tentacle_6 --effector 20 --input "$work/sway.json" --at 0.4 -o "$work/a.polyp"
xvfb-run -a -s "-screen 0 1600x1000x24" "$build/app/polyp" "$work/a.polyp" \
  --screenshot docs/images/demo.png --time 1.0
echo "wrote docs/images/demo.png"
