#!/usr/bin/env bash
# Installs the Debian 12 packages wvbi needs to build, test and distribute.
# Idempotent: when everything is present it only checks (well under a second) and prints nothing.
#   scripts/install-deps.sh            build + test dependencies (calculix-ccx: the cross-check
#                                      test tests/modal/test_ccx_crosscheck.cpp runs ccx; clang:
#                                      the libFuzzer targets of tests/fuzz, scripts/fuzz-smoke.sh;
#                                      chromium: tests/report/test_report_browser.cpp opens the
#                                      report page in headless Chromium; python3-vtk9:
#                                      test_export_cli reads the .vtu files back with VTK; octave:
#                                      test_python_examples runs the Octave snippet of
#                                      docs/formats.md -- about 75 s to install)
#   scripts/install-deps.sh --cluster  also Slurm and munge (for the Slurm integration test)
#   scripts/install-deps.sh --openfoam also OpenFOAM v1912, only to regenerate the aero test
#                                      fixtures (tests/data/openfoam/make_fixtures.sh); no
#                                      test or build needs it
#   scripts/install-deps.sh --turbsim  also gfortran and LAPACK, to build TurbSim from the
#                                      OpenFAST sources (scripts/build-turbsim.sh) for the
#                                      fresh-run case of tests/wind/test_turbsim_files.cpp
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache git
  libeigen3-dev libspectra-dev libsuitesparse-dev libfftw3-dev
  libyaml-cpp-dev libboost-test-dev libhdf5-dev libcli11-dev
  libfmt-dev libspdlog-dev libssl-dev
  clang
  openmpi-bin libopenmpi-dev gnuplot-nox
  calculix-ccx python3 python3-h5py python3-numpy python3-matplotlib chromium
  python3-vtk9 octave
)
if [[ "${1:-}" == "--cluster" ]]; then
  packages+=(slurm-wlm munge)
fi
if [[ "${1:-}" == "--turbsim" ]]; then
  packages+=(gfortran liblapack-dev)
fi
if [[ "${1:-}" == "--openfoam" ]]; then
  packages+=(openfoam)
fi

# One dpkg-query for all packages keeps the no-op case fast.
installed=$(dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null |
            awk '$4 == "installed" {print $1}' || true)
missing=()
for p in "${packages[@]}"; do
  grep -qx "$p" <<<"$installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
[[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
