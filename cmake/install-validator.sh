#!/usr/bin/env bash
# Installs the npm packages the tests run, pinned, into build/npm: the Khronos glTF validator
# (gltf-validator, the export tests) and three.js (three, which plays foreign and exported glTF
# files as web viewers do). Idempotent: nothing happens when those versions are there already.
set -euo pipefail

validator=2.0.0-dev.3.10
three=0.160.0
prefix=build/npm
has() {
  local installed="$prefix/node_modules/$1/package.json"
  [ -f "$installed" ] && grep -q "\"version\": \"$2\"" "$installed"
}
if has gltf-validator "$validator" && has three "$three"; then
  echo "deps: gltf-validator $validator and three $three present"
  exit 0
fi
echo "deps: installing gltf-validator $validator and three $three from the npm registry"
mkdir -p "$prefix"
# One command for both: npm removes packages that a later --no-save install does not name.
npm install --prefix "$prefix" --no-audit --no-fund --no-save "gltf-validator@$validator" "three@$three"
