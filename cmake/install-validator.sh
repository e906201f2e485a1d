#!/usr/bin/env bash
# Installs the Khronos glTF validator (npm package gltf-validator, pinned) into build/npm, where
# the export tests find it. Idempotent: nothing happens when that version is there already.
set -euo pipefail

version=2.0.0-dev.3.10
prefix=build/npm
installed="$prefix/node_modules/gltf-validator/package.json"
if [ -f "$installed" ] && grep -q "\"version\": \"$version\"" "$installed"; then
  echo "deps: gltf-validator $version present"
  exit 0
fi
echo "deps: installing gltf-validator $version from the npm registry"
mkdir -p "$prefix"
npm install --prefix "$prefix" --no-audit --no-fund --no-save "gltf-validator@$version"
