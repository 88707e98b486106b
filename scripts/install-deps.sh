#!/usr/bin/env bash
# Installs the Debian packages Vantage needs, only those that are missing. Safe to run again.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ccache git
  libeigen3-dev libpcl-dev liboctomap-dev libembree-dev libnanoflann-dev libtbb-dev libzstd-dev zlib1g-dev libpng-dev
  libgrpc++-dev libprotobuf-dev protobuf-compiler protobuf-compiler-grpc
  libpqxx-dev postgresql libboost-dev libboost-program-options-dev libspdlog-dev libssl-dev
  libgtest-dev libgmock-dev nlohmann-json3-dev libassimp-dev
  python3 procps openssl
  chromium
  clang libclang-rt-14-dev
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
# Node.js and npm may come from elsewhere than Debian's packages; what matters is that the commands exist.
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)
[ ${#missing[@]} -eq 0 ] && exit 0

echo "Installing missing Debian packages: ${missing[*]}"
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
