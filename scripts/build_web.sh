#!/usr/bin/env bash
# Builds the web app into www/pkg (release by default; `dev` for a quicker debug build).
set -euo pipefail
cd "$(dirname "$0")/.."
profile=${1:-release}
scripts/ensure_tools.sh web
# release: the workspace's `wasm-release` profile (fat LTO, stripped; see Cargo.toml).
flag="--profile wasm-release"
[ "$profile" = "dev" ] && flag=--dev
# wasm-opt is disabled in web/Cargo.toml ([package.metadata.wasm-pack.profile.custom]), so
# wasm-pack neither downloads binaryen nor picks up Debian's broken one.
wasm-pack build web $flag --target web --no-typescript --no-pack --out-dir ../www/pkg --out-name rotorlab_web
ls -l www/pkg/rotorlab_web_bg.wasm >&2
# Precompressed copies of the wasm and its JS beside them (release only; a dev build removes any
# old ones): scripts/serve.py, and a static host that serves precompressed files, send them to a
# browser that accepts them.
rm -f www/pkg/*.gz www/pkg/*.br
if [ "$profile" = "release" ]; then
  for f in www/pkg/rotorlab_web_bg.wasm www/pkg/rotorlab_web.js; do
    gzip -9 -n -k -f "$f"
    if command -v brotli >/dev/null 2>&1; then brotli -q 11 -k -f "$f"; fi
  done
  ls -l www/pkg/*.gz www/pkg/*.br 2>/dev/null >&2 || true
fi
