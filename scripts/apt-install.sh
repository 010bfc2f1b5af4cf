#!/usr/bin/env bash
# Install Debian packages only when a command they provide is missing: apt-install.sh CMD PKG [PKG...]
# Used by the Makefile so that a fresh machine (and CI) gets the system packages the tests need.
set -euo pipefail
cmd=$1; shift
if command -v "$cmd" >/dev/null 2>&1 || [ -x "$cmd" ]; then exit 0; fi
SUDO=""
if [ "$(id -u)" != 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "apt-install: need root to install $* (missing $cmd)" >&2; exit 1; fi
fi
echo "apt-install: installing $* ..." >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq >/dev/null
$SUDO apt-get install -y -qq --no-install-recommends "$@" >/dev/null
