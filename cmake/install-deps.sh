#!/bin/sh
# Installs the Debian 12 packages cglab builds and tests with. As root it runs apt-get itself;
# otherwise it prints the one apt-get line to run and fails. Quiet when nothing is missing.
set -eu
packages="build-essential cmake pkg-config python3-glad libosmesa6-dev libegl-dev libegl-mesa0
libgl1-mesa-dri libgl-dev libopengl-dev libglfw3-dev libx11-dev libimgui-dev libglm-dev libpng-dev libopenimageio-dev libcli11-dev
nlohmann-json3-dev libgtest-dev xvfb xauth clang-format
libfreetype-dev fonts-dejavu-core gnuplot-nox libcmark-gfm-dev libcmark-gfm-extensions-dev chromium"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" -eq 0 ]; then
  echo "cglab: installing$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends $missing >/dev/null
else
  echo "cglab: missing Debian packages; run:" >&2
  echo "  sudo apt-get install -y$missing" >&2
  exit 1
fi
