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
# Python: the venv module and the headers the extension builds against, from Debian's packages
# only where the interpreter lacks them (a python3 from elsewhere usually has both)
if has python && ! "${PYTHON:-python3}" -c 'import ensurepip, os, sysconfig; assert os.path.exists(os.path.join(sysconfig.get_paths()["include"], "Python.h"))' 2>/dev/null; then
  apt_pkgs+=(python3-venv python3-dev)
fi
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
  # Node.js is not installed here: Debian 12's is 18, and vite and vitest need 20.19 or 22.12 on
  node_version=$(node --version 2>/dev/null || echo none)
  if ! node -e 'const [a, b] = process.versions.node.split(".").map(Number); process.exit(a > 22 || (a === 22 && b >= 12) || (a === 20 && b >= 19) ? 0 : 1)' 2>/dev/null; then
    echo "setup: js/ needs Node.js 20.19+ (or 22.12+) with npm; found $node_version. Install it (nodejs.org, or NodeSource on Debian) and run again." >&2
    exit 1
  fi
  if [ ! -d js/node_modules ] || [ js/package-lock.json -nt js/node_modules/.package-lock.json ]; then
    echo "setup: npm ci in js/"
    (cd js && npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
