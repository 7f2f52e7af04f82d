#!/usr/bin/env bash
# The README's second command: installs what is missing, then runs every test: formatting and
# lints, the native test suite (physics, analysis, signal, CLI end to end, offscreen rendering,
# egui_kittest UI tests), the core built for wasm32, and the browser end-to-end test of the
# release web build in headless Chromium on WebGL2 and on WebGPU, and of the static site (dist/)
# served from a sub-path and offline.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/ensure_tools.sh test

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy (native)"
cargo clippy --workspace --all-targets -- -D warnings
echo "== cargo clippy (wasm32: core and web)"
cargo clippy -p rotorlab-core -p rotorlab-web --target wasm32-unknown-unknown -- -D warnings
echo "== cargo test --workspace"
cargo test --workspace
echo "== web build (release), the static site (dist/) and the browser end-to-end test"
scripts/build_site.sh
node tests/browser/run.mjs
