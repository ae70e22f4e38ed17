#!/usr/bin/env bash
# Installs the Debian packages tirewear needs, only those that are missing.
set -euo pipefail
packages=(git cmake ninja-build g++ clang-format libtomlplusplus-dev libcli11-dev libfmt-dev
  nlohmann-json3-dev libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev libtbb-dev
  python3-pandas clang libclang-rt-14-dev libnlopt-cxx-dev libpugixml-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-distributed
  chromium chromium-driver python3-selenium)
# python3-pandas: tests/check_csv_pandas.py reads every CSV the tool writes; clang and
# libclang-rt-14-dev (libFuzzer, the sanitizer runtimes): the fuzz preset and test.sh's fuzz stage;
# libnlopt-cxx-dev: the least-squares fits of tirewear fit-tire and calibrate (jobs/);
# libpugixml-dev: GPX tracks (io/route_file);
# pybind11-dev, python3-dev, python3-numpy: the Python module (python/, for /usr/bin/python3);
# python3-pytest: its tests; python3-distributed: sweeps on a Dask cluster (tirewear.distributed);
# chromium, chromium-driver, python3-selenium: tests/python/test_report_browser.py opens every
# HTML report in headless Chromium (console errors, rendered plots, screenshots)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}"
fi
# The HTML report's plotting libraries (vega, vega-lite, vega-embed; docs/report.md) from the npm
# registry at the versions of the committed package-lock.json, into node_modules/ (git-ignored),
# again whenever the lockfile is newer than the installed tree. npm from Debian's package npm.
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if ! command -v npm >/dev/null 2>&1; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq npm
fi
if [ ! -d "$repo/node_modules" ] || [ "$repo/package-lock.json" -nt "$repo/node_modules" ]; then
  (cd "$repo" && npm ci --ignore-scripts --no-audit --no-fund)
  touch "$repo/node_modules"
fi
