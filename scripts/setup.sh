#!/usr/bin/env bash
# Installs everything the build, the demo and the tests need, and nothing twice:
# Debian packages (when missing), the Python venv .venv, the npm packages of js/.
# Usage: scripts/setup.sh [cpp] [python] [js] [browser]   (no argument: all of them)
set -euo pipefail
cd "$(dirname "$0")/.."
want="${*:-cpp python js browser}"
has() { [[ " $want " == *" $1 "* ]]; }

apt_pkgs=()
has cpp && apt_pkgs+=(cmake ninja-build g++ libgtest-dev nlohmann-json3-dev libeigen3-dev libglm-dev)
has browser && apt_pkgs+=(chromium)
missing=()
for p in "${apt_pkgs[@]}"; do dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p"); done
if ((${#missing[@]})); then
  echo "setup: installing Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

if has python; then
  PY="${PYTHON:-python3}"
  if [ ! -x .venv/bin/python ]; then
    echo "setup: creating .venv with $($PY --version)"
    "$PY" -m venv .venv
  fi
  stamp=.venv/.threepoint-requirements
  req=$(cat reference/requirements.txt python/requirements-dev.txt 2>/dev/null | sha1sum | cut -c1-12)
  if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$req" ]; then
    .venv/bin/python -m pip install -q --upgrade pip
    .venv/bin/python -m pip install -q -r reference/requirements.txt
    [ -f python/requirements-dev.txt ] && .venv/bin/python -m pip install -q -r python/requirements-dev.txt
    echo "$req" > "$stamp"
  fi
fi

if has js && [ -f js/package.json ]; then
  if [ ! -d js/node_modules ] || [ js/package-lock.json -nt js/node_modules/.package-lock.json ]; then
    echo "setup: npm ci in js/"
    (cd js && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
