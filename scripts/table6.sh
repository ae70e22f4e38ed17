#!/usr/bin/env bash
# Table 6 of Schuette and Sextro, "Tire Wear Reduction Based on an Extended Multibody Rear Axle
# Model", Vehicles 2021, 3(2), 233-256: the projected 40,000 km wear of one wheel at a constant
# 100 km/h on ISO 8608 class C, for the series setup, the RECONSTRUCTED setups 23-38 and the
# final setup (scenarios/rear_axle_setups.toml), from the converged projection (the setups
# file's [projection]: 5 road seeds of a long constant phase each, docs/projection.md).
# Prints, per setup: the mass per wheel (mean of the two mirror-image wheels) [g], its change
# against the series [%], the left and right wheels' masses and their coefficient of variation
# over the seeds, and the paper's value where table 6 or section 5 gives one.
# Usage: scripts/table6.sh [TIREWEAR_BINARY] [THREADS]   (default: build/release/tirewear, 2)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/release/tirewear}
threads=${2:-2}
out=build/table6
rm -rf "$out"
mkdir -p "$out"
start=$(date +%s)
"$bin" sweep scenarios/rear_axle_setups.toml -j "$threads" -o "$out/sweep" >"$out/sweep.log" 2>&1
end=$(date +%s)
awk -F, -v seconds=$((end - start)) '
  NR == 1 {
    for (i = 1; i <= NF; ++i) col[$i] = i
    need["left.projection.mass_loss_g"]; need["right.projection.mass_loss_g"]
    need["left.projection.mass_loss_cv"]; need["right.projection.mass_loss_cv"]
    for (k in need) if (!(k in col)) { print "table6: no column " k " in sweep.csv" > "/dev/stderr"; exit 1 }
    next
  }
  {
    c = $1 + 0
    if ($(col["status"]) != "ok") { print "table6: case " c " failed" > "/dev/stderr"; bad = 1; next }
    l[c] = $(col["left.projection.mass_loss_g"]); r[c] = $(col["right.projection.mass_loss_g"])
    lcv[c] = $(col["left.projection.mass_loss_cv"]); rcv[c] = $(col["right.projection.mass_loss_cv"])
    n = c
  }
  END {
    if (bad) exit 1
    paper[0] = "470"; paper[1] = "575"; paper[7] = "419 (-10.9 %)"; paper[8] = "428 (-8.9 %)"
    paper[16] = "560"; paper[17] = "204 (-56.6 %)"
    series = (l[0] + r[0]) / 2
    printf "%-7s %9s %8s %9s %9s %7s %7s  %s\n", "setup", "g/wheel", "vs ser.", "left g", "right g", "cv L", "cv R", "paper (table 6, section 5)"
    for (c = 0; c <= n; ++c) {
      name = c == 0 ? "series" : (c == 17 ? "final" : c + 22)
      m = (l[c] + r[c]) / 2
      printf "%-7s %9.1f %+7.1f%% %9.1f %9.1f %7.3f %7.3f  %s\n", name, m, 100 * (m / series - 1), l[c], r[c], lcv[c], rcv[c], (c in paper) ? paper[c] " g" : ""
    }
    printf "wall time: %d s\n", seconds
  }' "$out/sweep/sweep.csv"
