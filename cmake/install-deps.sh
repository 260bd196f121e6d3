#!/bin/sh
# Installs what building ephyra needs and is missing, on Debian/Ubuntu: Eigen 3.4
# (libeigen3-dev), CMake, g++ and make. Does nothing when all are there; uses sudo only
# when not root. Elsewhere it says what to install. Usage: sh cmake/install-deps.sh
set -eu

# A package counts as present when dpkg has it installed; the tools also when they are
# on PATH from elsewhere (e.g. a newer CMake in /usr/local).
is_present() {
  case "$1" in
    cmake | make) command -v "$1" >/dev/null 2>&1 && return 0 ;;
    g++) command -v g++ >/dev/null 2>&1 && return 0 ;;
  esac
  dpkg -s "$1" 2>/dev/null | grep -q '^Status: install ok installed'
}

if ! command -v apt-get >/dev/null 2>&1 || ! command -v dpkg >/dev/null 2>&1; then
  for core in /usr/include/eigen3/Eigen/Core /usr/local/include/eigen3/Eigen/Core \
              /opt/homebrew/include/eigen3/Eigen/Core; do
    [ -f "$core" ] && exit 0
  done
  echo "install-deps: no apt-get here. Install Eigen 3.4, CMake >= 3.20 and a C++20 compiler:" >&2
  echo "  Fedora: dnf install eigen3-devel cmake gcc-c++ make    macOS: brew install eigen cmake" >&2
  echo "then configure with -DEigen3_DIR=<prefix>/share/eigen3/cmake if CMake does not find Eigen." >&2
  exit 1
fi

missing=""
for package in libeigen3-dev cmake g++ make; do
  is_present "$package" || missing="$missing $package"
done
[ -z "$missing" ] && exit 0

if [ "$(id -u)" -eq 0 ]; then
  as_root=""
elif command -v sudo >/dev/null 2>&1; then
  as_root="sudo"
else
  echo "install-deps: missing:$missing; run this script as root or install sudo." >&2
  exit 1
fi

echo "install-deps: installing$missing"
# Unattended (CI has no stdin): no prompts, no recommended extras.
$as_root env DEBIAN_FRONTEND=noninteractive apt-get update -q
# shellcheck disable=SC2086  # $missing is a list of package names
$as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing
