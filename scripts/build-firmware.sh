#!/bin/sh
# `make firmware`: the standard ESP-IDF build of firmware/esp32s3 (idf.py set-target esp32s3 on
# the first run, then idf.py build and idf.py size), when an ESP-IDF environment is active
# (IDF_PATH set and idf.py and the Xtensa toolchain on PATH, as `. $IDF_PATH/export.sh` leaves
# them). Without one it says what is missing and exits 0: the host build and tests do not need it.
# Supported ESP-IDF: 5.4, 5.5 and 6.0 (docs/firmware.md).
set -u
project=$(cd "$(dirname "$0")/../firmware/esp32s3" && pwd)
missing=""
[ -n "${IDF_PATH:-}" ] || missing="IDF_PATH is not set"
[ -z "$missing" ] && ! command -v idf.py > /dev/null 2>&1 && missing="idf.py is not on PATH"
[ -z "$missing" ] && ! command -v xtensa-esp32s3-elf-gcc > /dev/null 2>&1 && missing="xtensa-esp32s3-elf-gcc is not on PATH"
if [ -n "$missing" ]; then
  echo "make firmware: no ESP-IDF environment ($missing); nothing built."
  echo "  Install ESP-IDF 5.4, 5.5 or 6.0, run '. \$IDF_PATH/export.sh', then 'make firmware' (docs/firmware.md)."
  exit 0
fi
cd "$project" || exit 1
echo "make firmware: ESP-IDF $(idf.py --version 2>/dev/null) in $IDF_PATH"
if ! grep -q '^CONFIG_IDF_TARGET="esp32s3"' sdkconfig 2>/dev/null; then
  idf.py set-target esp32s3 || exit 1
fi
idf.py build || exit 1
# The image and the internal-memory budget (IRAM, DRAM; PSRAM holds the camera's frames).
idf.py size
