#!/usr/bin/env bash
# Installs what building and testing RotorLab needs, when it is missing, on a fresh Debian machine
# of the project's kind (Rust via rustup already there). Quick when everything is present.
#   scripts/ensure_tools.sh web      # wasm32 target, wasm-pack, wasm-bindgen-cli (Cargo.lock version)
#   scripts/ensure_tools.sh test     # the above + Debian packages for headless rendering/browser + npm packages
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-test}

say() { printf '[ensure_tools] %s\n' "$*" >&2; }

if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
  say "adding rustup target wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi

if ! command -v wasm-pack >/dev/null 2>&1; then
  say "installing wasm-pack"
  cargo install wasm-pack --locked
fi

# wasm-bindgen-cli must be exactly the wasm-bindgen version in Cargo.lock; with it on PATH
# wasm-pack downloads nothing. (No --locked: its own lock file pins a crate the registry lacks.)
bindgen_version=$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock)
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$bindgen_version" ]; then
  say "installing wasm-bindgen-cli $bindgen_version"
  cargo install wasm-bindgen-cli --version "$bindgen_version" --force
fi

# Debian's binaryen (version 108) produces a wasm that breaks at load: never let it be used.
if command -v wasm-opt >/dev/null 2>&1 && wasm-opt --version 2>/dev/null | grep -q 'version 10[0-9]'; then
  say "warning: an old wasm-opt is on PATH ($(command -v wasm-opt)); the build disables wasm-opt anyway"
fi

# Installs Debian packages (after one apt-get update).
apt_install() {
  say "installing Debian packages: $*"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "$@" >/dev/null
}

# scripts/serve.sh serves www/ with Python's http.server (scripts/serve.py).
if ! command -v python3 >/dev/null 2>&1; then
  apt_install python3
fi
# scripts/build_web.sh writes brotli copies of the wasm when it can (gzip ones always).
if ! command -v brotli >/dev/null 2>&1; then
  apt_install brotli || say "brotli could not be installed: the build writes gzip copies only"
fi

if [ "$what" = "test" ]; then
  packages="chromium chromium-driver mesa-vulkan-drivers libvulkan1 libegl1 libgl1 libgles2 fonts-dejavu-core"
  missing=""
  for p in $packages; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
  done
  # The browser test runs on Node (any packaged nodejs >= 18 will do) and installs with npm.
  command -v node >/dev/null 2>&1 || missing="$missing nodejs"
  command -v npm >/dev/null 2>&1 || missing="$missing npm"
  if [ -n "$missing" ]; then
    # shellcheck disable=SC2086 # one word per package
    apt_install $missing
  fi
  if [ ! -d tests/browser/node_modules/playwright-core ]; then
    say "installing npm packages of tests/browser (from package-lock.json)"
    (cd tests/browser && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
