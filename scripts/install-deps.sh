#!/usr/bin/env bash
# Installs every build, test and run-time dependency of the suite from Debian (and the
# Khronos glTF validator from npm, for the tests). Idempotent; quiet when all is present.
set -euo pipefail

PKGS=(
  build-essential cmake ninja-build pkg-config
  libxml2-dev libxslt1-dev xsltproc
  libxml2-utils          # xmllint: checking PHA programs against pha/schema/pha.rng (docs/tools.md)
  libglm-dev libtinygltf-dev nlohmann-json3-dev
  libvtk9-dev
  libvtk9-qt-dev         # pha-studio: Qt 5 Widgets and Test (qtbase5-dev) and VTK's QVTKOpenGLNativeWidget
  libgtest-dev libgmock-dev libbenchmark-dev
  ogre-1.12-tools libogre-1.12-dev
  xvfb xauth clang-format
  libpng-dev zlib1g-dev
  libfreetype-dev fonts-dejavu-core   # the plot font generator (scripts/gen-plot-font.sh)
  view3dscene            # tovrmlx3d: the tests translate between X3D encodings with it
  clang libclang-rt-14-dev
)

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get -o DPkg::Lock::Timeout=600 update -qq
  $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The Khronos glTF validator (tests only); kept inside the project's build-tools folder.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tools="$here/.tools"
if command -v npm >/dev/null 2>&1 && [ ! -f "$tools/node_modules/gltf-validator/package.json" ]; then
  mkdir -p "$tools"
  (cd "$tools" && npm install --silent --no-audit --no-fund gltf-validator@2.0.0-dev.3.10 >/dev/null 2>&1) \
    || echo "install-deps: note: npm could not install gltf-validator; glTF validation tests will be skipped"
fi
exit 0
