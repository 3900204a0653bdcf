#!/usr/bin/env bash
# Installs every Debian 12 package the project needs to build, test and
# run. Idempotent; run as root (or with sudo available).
set -euo pipefail
packages=(
  build-essential cmake pkg-config ca-certificates
  zlib1g-dev                      # gzip worlds
  libcmocka-dev                   # unit tests
  clang-14 llvm-14                # libFuzzer and sanitizers
  libcurl4-openssl-dev            # URL loading
  libosmesa6-dev libglfw3-dev python3-glad  # rendering: headless and window
  libopenimageio-dev libpng-dev   # image files read; PNG snapshots written
  duktape-dev                     # ECMAScript for Script nodes (built from its source)
  libfreetype-dev libfontconfig-dev fontconfig fonts-dejavu-core  # Text: fonts and outlines
  libglu1-mesa-dev                # Text: GLU's tessellator (linked from its archive)
  libavformat-dev libavcodec-dev libswscale-dev  # MovieTexture (a plugin: FFmpeg)
  ffmpeg                          # tests: movies made to measure
  libsndfile1-dev                 # AudioClip (a plugin: libsndfile)
  libopenal-dev                   # the player's sound
  xvfb xdotool                    # window tests (a display; the player driven by input)
)
sudo=
if [ "$(id -u)" != 0 ]; then sudo=sudo; fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
echo "install-deps: all ${#packages[@]} packages present"
