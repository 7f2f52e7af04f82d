#!/usr/bin/env bash
# Builds the benchmark natively and as wasm32 (wasm-pack, Node target), runs both, and prints
# workload, native median, wasm median and wasm/native ratio.
# Usage: bench/wasm-node/run.sh [REPS]   (default 11 timed repetitions after a 0.3 s warm-up,
# in each of ROUNDS=3 rounds that run every build in turn)
# Extra wasm columns:
#   SIMD=1 (default; SIMD=0 to skip): built with -C target-feature=+simd128 and rustfft's
#          wasm_simd kernels (separate target dir target/simd, output pkg-simd/).
#   WASM_OPT=/path/to/wasm-opt: the plain module after binaryen `wasm-opt -O3` (pkg-opt/), and
#          with SIMD=1 the simd128 module after it too (pkg-simd-opt/).
# The plain "wasm" column is what the web app ships: no simd128, no wasm-opt.
set -euo pipefail
cd "$(dirname "$0")"
REPS="${1:-11}"
ROUNDS="${ROUNDS:-3}"
SIMD="${SIMD:-1}"
export CARGO_TARGET_DIR="$PWD/target"
# The wasm builds use the profile the web app ships with (`wasm-release`: fat LTO, one codegen
# unit; Cargo.toml here repeats the main workspace's), the native one the CLI's (`release`).
WP=(wasm-pack build --profile wasm-release --target nodejs --no-pack --no-typescript)

echo "building native (release)..." >&2
cargo build --release --offline --bin native >&2
echo "building wasm32 (wasm-release, no wasm-opt)..." >&2
"${WP[@]}" >&2
if [[ "$SIMD" == 1 ]]; then
  echo "building wasm32 with simd128 -> pkg-simd/ ..." >&2
  CARGO_TARGET_DIR="$PWD/target/simd" \
    CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="-C target-feature=+simd128" \
    "${WP[@]}" --out-dir pkg-simd -- --features wasm-simd >&2
fi
# wasm-opt -O3 of folder $1 into folder $2 (the features rustc's wasm32 target emits, + SIMD).
wasm_opt() {
  rm -rf "$2" && cp -r "$1" "$2"
  "$WASM_OPT" -O3 --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
    --enable-mutable-globals --enable-multivalue --enable-reference-types --enable-simd \
    "$1/rotorlab_wasm_bench_bg.wasm" -o "$2/rotorlab_wasm_bench_bg.wasm"
}
if [[ -n "${WASM_OPT:-}" ]]; then
  echo "wasm-opt -O3 -> pkg-opt/ ..." >&2
  wasm_opt pkg pkg-opt
  if [[ "$SIMD" == 1 ]]; then
    echo "wasm-opt -O3 of the simd128 build -> pkg-simd-opt/ ..." >&2
    wasm_opt pkg-simd pkg-simd-opt
  fi
fi

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# The builds run in turn, ROUNDS times over, so a background load that comes and goes hits
# them all alike; a row's figure is the median over the rounds of each round's median.
cmds=("./target/release/native $REPS" "node bench.js $REPS")
names="native,wasm"
if [[ "$SIMD" == 1 ]]; then cmds+=("env PKG=pkg-simd node bench.js $REPS"); names+=",wasm+simd"; fi
if [[ -n "${WASM_OPT:-}" ]]; then
  cmds+=("env PKG=pkg-opt node bench.js $REPS"); names+=",wasm-opt"
  if [[ "$SIMD" == 1 ]]; then
    cmds+=("env PKG=pkg-simd-opt node bench.js $REPS"); names+=",simd+opt"
  fi
fi
files=()
for i in "${!cmds[@]}"; do files+=("$tmp/$i"); done
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)" >&2
for ((r = 1; r <= ROUNDS; r++)); do
  echo "round $r of $ROUNDS..." >&2
  for i in "${!cmds[@]}"; do ${cmds[$i]} >> "${files[$i]}"; done
done
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)" >&2

IFS=, read -r -a labels <<< "$names"
for i in "${!files[@]}"; do
  echo "# ${labels[$i]}: name median_ms min_ms max_ms reps checksum"
  cat "${files[$i]}"
done
echo
echo "ms per unit (streaming rows: per column), median over $ROUNDS rounds of the median of $REPS;"
echo "ratio = variant / native; the second table: the fastest repetition of any round"
# Join on the workload name; per build and workload, the median of the rounds' medians.
awk -F'\t' -v names="$names" '
  FNR == 1 { file++ }
  {
    c = ++cnt[file, $1]; m[file, $1, c] = $2 + 0; sum[file, $1] = $6
    if (!((file, $1) in mn) || $3 + 0 < mn[file, $1]) mn[file, $1] = $3 + 0
    if (!($1 in seen)) { seen[$1] = 1; order[++n] = $1 }
  }
  END {
    for (key in cnt) {
      split(key, kk, SUBSEP); f = kk[1]; w = kk[2]; c = cnt[key]
      for (i = 2; i <= c; i++) { x = m[f, w, i]; for (j = i - 1; j >= 1 && m[f, w, j] > x; j--) m[f, w, j + 1] = m[f, w, j]; m[f, w, j + 1] = x }
      med[f, w] = (c % 2) ? m[f, w, (c + 1) / 2] : (m[f, w, c / 2] + m[f, w, c / 2 + 1]) / 2
    }
    nv = split(names, nm, ",")
    line = sprintf("%-26s %12s", "workload", nm[1])
    for (v = 2; v <= nv; v++) line = line sprintf(" %12s %6s", nm[v], "ratio")
    print line
    for (i = 1; i <= n; i++) {
      k = order[i]
      nat = ((1, k) in med) ? med[1, k] : ""
      line = sprintf("%-26s %12s", k, nat == "" ? "-" : sprintf("%.4f", nat))
      for (v = 2; v <= nv; v++) {
        x = ((v, k) in med) ? sprintf("%.4f", med[v, k]) : "-"
        r = (nat != "" && nat > 0 && (v, k) in med) ? sprintf("%.2f", med[v, k] / nat) : "-"
        line = line sprintf(" %12s %6s", x, r)
      }
      print line
    }
    print ""
    line = sprintf("%-26s %12s", "min", nm[1])
    for (v = 2; v <= nv; v++) line = line sprintf(" %12s %6s", nm[v], "ratio")
    print line
    for (i = 1; i <= n; i++) {
      k = order[i]
      nat = ((1, k) in mn) ? mn[1, k] : ""
      line = sprintf("%-26s %12s", k, nat == "" ? "-" : sprintf("%.4f", nat))
      for (v = 2; v <= nv; v++) {
        x = ((v, k) in mn) ? sprintf("%.4f", mn[v, k]) : "-"
        r = (nat != "" && nat > 0 && (v, k) in mn) ? sprintf("%.2f", mn[v, k] / nat) : "-"
        line = line sprintf(" %12s %6s", x, r)
      }
      print line
    }
    # The checksums must agree between builds (same computation): report any that differ by
    # more than 1e-9 relative.
    bad = 0
    for (i = 1; i <= n; i++) {
      k = order[i]
      if (!((1, k) in sum)) continue
      for (v = 2; v <= nv; v++) {
        if (!((v, k) in sum)) continue
        a = sum[1, k] + 0; b = sum[v, k] + 0; d = a - b; if (d < 0) d = -d
        s = (a < 0 ? -a : a); if (d > 1e-9 * (s > 1 ? s : 1)) { bad = 1; print "checksum differs: " k " " nm[v] " " b " vs native " a }
      }
    }
    if (!bad) print "checksums: every build agrees with native to 1e-9 relative"
  }' "${files[@]}"
