#!/usr/bin/env bash
# The README's first command: builds the web app in release mode and serves www/ on
# http://127.0.0.1:8080 (the default lesson opens). Ctrl-C stops the server.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build_web.sh release
port=${PORT:-8080}
echo "RotorLab is at http://127.0.0.1:$port/  (Ctrl-C to stop)"
# Like `python3 -m http.server`, and it sends the precompressed wasm (about a third of the bytes).
exec python3 scripts/serve.py --port "$port" --directory www
