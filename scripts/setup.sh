#!/usr/bin/env bash
# Installs every Debian 12 package ballmouse needs to build, run and test. Safe to re-run:
# when everything is already installed it does nothing.
set -euo pipefail

packages=(
  # toolchain and build
  cmake ninja-build pkg-config g++ clang libclang-rt-14-dev clang-format python3
  # host libraries
  nlohmann-json3-dev libcli11-dev libopenmesh-dev libglm-dev
  libhidapi-dev libusb-1.0-0-dev libserialport-dev
  # the sculptor's window
  libglfw3-dev libepoxy-dev libimgui-dev libstb-dev
  # tests and benchmarks
  libgtest-dev libbenchmark-dev spacenavd libspnav-dev
  git  # docs.citations reads the tracked files
  xvfb xauth mesa-utils
  # the window tests' hands and eyes: xdotool drives the pointer and keys, xwd captures the screen
  xdotool x11-apps
  # the man pages, completion, install and .deb tests (cpack's shlibdeps needs file and dpkg-dev)
  man-db bash-completion desktop-file-utils file dpkg-dev lintian
  # the Linux USB/HID test: a Debian kernel booted under QEMU (the kernel itself is fetched
  # at test time by tests/system/linux-usb)
  qemu-system-x86 busybox-static
  # firmware
  gcc-avr avr-libc binutils-avr simavr libsimavr-dev libelf-dev
  # the programs `ballmouse bridge flash` runs (Caterina, HalfKay, factory DFU)
  avrdude teensy-loader-cli dfu-programmer
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=()
if [ "$(id -u)" -ne 0 ]; then
  sudo=(sudo)
fi
echo "setup: installing ${missing[*]}"
"${sudo[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
  "${missing[@]}"
