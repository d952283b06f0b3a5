#!/usr/bin/env bash
# Builds the .deb, installs it, and checks the installed program: `diaphane --version` and
# `diaphane info` on the installed demo case.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build --target package
deb=$(ls -t build/diaphane_*.deb | head -n 1)
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --reinstall "./$deb"
command -v diaphane
diaphane --version
diaphane info /usr/share/diaphane/demo/demo.diaphane.json
test -f /usr/share/applications/diaphane.desktop
test -f /usr/share/icons/hicolor/scalable/apps/diaphane.svg
echo "package check: ok ($deb)"
