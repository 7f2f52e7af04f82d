#!/usr/bin/env bash
# Builds the deployable static site into dist/: the release web build (scripts/build_web.sh)
# with content-hashed file names (a browser may cache them for ever; a new build has new names),
# brotli and gzip copies beside the big files, relative links only (it works from any sub-path,
# such as https://USER.github.io/rotorlab/) and a service worker that keeps the page working
# offline after the first visit. Upload dist/ as it is to any static host (README: "Deploy").
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build_web.sh release
python3 scripts/make_dist.py --from www --to dist
