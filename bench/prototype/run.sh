#!/usr/bin/env bash
# Replays logs of the report's prototype in the prototype itself (headless Chromium) and writes
# every animated object's joints per 16 ms step (prototype_poses.mjs), for compare.py to hold
# `polyp-cli replay` against. Not run by CI (it needs Chromium and the prototype's site).
#   bench/prototype/run.sh --prototype DIR [--out DIR] [--steps N] LOG_NAME...   (e.g. ParentVS_Test2)
# DIR: a checkout of the prototype (lbertrand417/sketching-animation, ISC licence) with its logs
# in DIR/tests. Needs Debian's chromium and node + npm (installs playwright-core and three 0.139.2
# under build/prototype on first use).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
args=() proto=""
while [ $# -gt 0 ]; do
  case $1 in --prototype) proto=$2; shift 2 ;; *) args+=("$1"); shift ;; esac
done
[ -n "$proto" ] && [ -d "$proto/js" ] || { echo "usage: run.sh --prototype DIR [--out DIR] LOG_NAME..." >&2; exit 2; }
[ -x /usr/bin/chromium ] || { echo "needs Debian's chromium: apt-get install -y chromium" >&2; exit 2; }
work=$root/build/prototype
mkdir -p "$work"
if [ ! -d "$work/node_modules/playwright-core" ]; then
  (cd "$work" && npm install --no-audit --no-fund --silent playwright-core@1.66.0 three@0.139.2 >/dev/null)
fi
site=$(mktemp -d)
port=${PORT:-8768}
cp -r "$proto"/. "$site"/
mkdir -p "$site/three.js/build" "$site/three.js/examples/jsm/controls"
cp "$work/node_modules/three/build/three.module.js" "$site/three.js/build/"
cp "$work/node_modules/three/examples/jsm/controls/OrbitControls.js" "$site/three.js/examples/jsm/controls/"
python3 -m http.server "$port" --bind 127.0.0.1 --directory "$site" >/dev/null 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true; rm -rf "$site"' EXIT
for _ in $(seq 1 50); do curl -fsS -o /dev/null "http://127.0.0.1:$port/index.html" 2>/dev/null && break; sleep 0.2; done
cp "$here/prototype_poses.mjs" "$work/" && node "$work/prototype_poses.mjs" --port "$port" "${args[@]}"
