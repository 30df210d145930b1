#!/usr/bin/env bash
# Builds NREL's TurbSim (OpenFAST v5.0.0 sources) into PREFIX/bin/turbsim, for the cross-check of
# wvbi's .bts reader against TurbSim (tests/wind/test_turbsim_files.cpp; docs/validation.md,
# "TurbSim cross-check"). TurbSim is not a Debian package. Only the three modules TurbSim needs
# are configured (nwtc-library, version, turbsim): about 6 min of one core on a loaded machine.
#   scripts/install-deps.sh --turbsim     # gfortran, liblapack-dev
#   scripts/build-turbsim.sh [PREFIX]     # default PREFIX: $HOME/.local; then put PREFIX/bin on PATH
# OPENFAST_GIT=URL_OR_PATH overrides the repository (e.g. a local mirror).
set -euo pipefail

prefix=${1:-$HOME/.local}
commit=2895884d2be01862173c88d70f86b358d2f1a50a   # OpenFAST v5.0.0
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

git -C "$work" init -q src
git -C "$work/src" fetch -q --depth 1 "${OPENFAST_GIT:-https://github.com/OpenFAST/openfast.git}" "$commit"
git -C "$work/src" checkout -q FETCH_HEAD -- CMakeLists.txt cmake modules/nwtc-library \
    modules/version modules/turbsim

# The top-level CMakeLists.txt adds every OpenFAST module and the glue codes: keep TurbSim's.
python3 - "$work/src/CMakeLists.txt" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
s, n = re.subn(r'set\(OPENFAST_MODULES\n.*?\n\)', 'set(OPENFAST_MODULES\n  nwtc-library\n  version\n  turbsim\n)', s, flags=re.S)
assert n == 1, "OPENFAST_MODULES list not found"
s = s.replace('-I ${CMAKE_SOURCE_DIR}/modules/icefloe/src/interfaces/FAST/', '')
s = s.replace('add_subdirectory(glue-codes)', '# add_subdirectory(glue-codes)')
open(p, 'w').write(s)
PY

cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DVARIABLE_TRACKING=OFF \
      -DBUILD_TESTING=OFF >/dev/null
cmake --build "$work/build" --target turbsim -j "$(nproc)"
install -D -m 0755 "$work/build/modules/turbsim/turbsim" "$prefix/bin/turbsim"
echo "build-turbsim: installed $prefix/bin/turbsim"
