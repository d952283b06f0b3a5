#!/usr/bin/env bash
# Installs every build, test and run dependency of Diaphane from Debian 12 packages.
# Idempotent: packages already present are left alone, and nothing outside apt is downloaded.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config file
  # Qt 6: Widgets, OpenGL, OpenGLWidgets, Test, LinguistTools
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-tools-dev qt6-tools-dev-tools
  qt6-l10n-tools qt6-translations-l10n libgl-dev
  # maths, data formats
  libglm-dev nlohmann-json3-dev zlib1g-dev
  # DICOM (DCMTK) and JPEG 2000 (OpenJPEG, because free DCMTK lacks it)
  libdcmtk-dev dcmtk libopenjp2-7-dev
  # meshes: Assimp for OBJ and glTF; VTK 9.1 for file I/O (and rendering, in bench only)
  libassimp-dev libvtk9-dev
  # headless GL tests: Xvfb with Mesa llvmpipe
  xvfb xauth libgl1-mesa-dri libegl-mesa0 mesa-utils
  # the optional OpenXR headset session: the Khronos loader and headers (no runtime: a headset's
  # runtime, Monado or SteamVR, comes from its vendor; docs/xr.md)
  libopenxr-dev libopenxr-loader1 libx11-dev
  # benchmark peer for DICOM loading speed
  dcm2niix
  # source formatting (scripts/check-format.sh, .clang-format)
  clang-format-14
  # fuzzing (scripts/run-fuzz.sh): clang++-14 and its libFuzzer, ASan and UBSan runtimes
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
