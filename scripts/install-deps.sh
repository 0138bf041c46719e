#!/usr/bin/env bash
# Installs every Debian package Walkcycle builds, tests and renders with.
# Run as root (or through sudo). Safe to run again: apt-get skips what is there.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake ninja-build pkg-config git \
  libeigen3-dev libglm-dev libembree-dev libtbb-dev \
  libopenexr-dev openimageio-tools \
  freeglut3-dev libgl-dev libglu1-mesa-dev libgl1-mesa-dri mesa-utils \
  catch2 libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libfmt-dev libbenchmark-dev liborocos-kdl-dev \
  librsvg2-dev libcairo2-dev libfreetype-dev fonts-dejavu-core libspng-dev hyperfine \
  clang-format clang-tidy clang libclang-rt-14-dev \
  xvfb xauth ffmpeg python3 \
  slurm-wlm munge parallel >/dev/null
