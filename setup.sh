#!/usr/bin/env bash
# Installs what mapf needs on Debian 12 (when missing) and builds it into build/.
# Usage: ./setup.sh            (MAPF_WERROR=ON in the environment turns warnings into errors)
set -euo pipefail
cd "$(dirname "$0")"

packages=(build-essential cmake pkg-config libgtest-dev libtinyxml2-dev
          libompl-dev libfcl-dev libccd-dev libeigen3-dev libcgal-dev
          libyaml-cpp-dev curl parallel python3 python3-dev python3-pybind11 python3-numpy python3-pytest)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# The Python bindings are built for Debian's python3 (with numpy and pytest), even when
# another python3 (pyenv, conda) comes first on PATH.
python=()
[ -x /usr/bin/python3 ] && python=(-DPython3_EXECUTABLE=/usr/bin/python3)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" -DMAPF_WERROR="${MAPF_WERROR:-OFF}" \
      -DMAPF_PYTHON=ON "${python[@]}" >/dev/null
cmake --build build -j"$(nproc)"
