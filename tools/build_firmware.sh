#!/bin/sh
# Builds an Arduino Mega 2560 sketch folder into an ELF with Debian's toolchain: gcc-avr, avr-libc and
# the Arduino AVR core of arduino-core-avr (its core and its Wire library), as the Arduino IDE would
# for board "mega", cpu "atmega2560", with one difference: the sketch's .ino files are compiled as
# C++ after `#include <Arduino.h>`, without the IDE's generated prototypes (define functions before
# use). Debian's gcc-avr 5.4 needs -DDECIMAL_DIG=17 for the core's WString.cpp.
#
#   tools/build_firmware.sh SKETCH_DIR OUT.elf [WORK_DIR]
#
# The sketch's objects go to WORK_DIR (default: a temporary folder beside OUT.elf); the core's and
# Wire's, the same for every sketch, are built once into arduino-core/ beside OUT.elf and shared.
#
# Exit status: 0 built; 2 bad arguments, no toolchain, or a sketch that does not compile (the
# compiler's messages on stderr).
set -eu
if [ $# -lt 2 ]; then
  echo "usage: $0 SKETCH_DIR OUT.elf [WORK_DIR]" >&2
  exit 2
fi
sketch=$1
out=$2
# Without WORK_DIR the sketch's objects go to a folder of this process's own (two builds of one sketch
# may run at once: a test suite's parallel tests), removed after the link.
work=${3:-$(dirname "$out")/$(basename "$out" .elf).build.$$}
[ $# -ge 3 ] || trap 'rm -rf "$work"' EXIT
core=${ARDUINO_AVR_DIR:-/usr/share/arduino/hardware/arduino/avr}
cc=${AVR_GCC:-avr-gcc}
cxx=${AVR_GXX:-avr-g++}
for tool in "$cc" "$cxx"; do
  command -v "$tool" >/dev/null 2>&1 || { echo "$0: $tool not found (tools/setup.sh installs gcc-avr)" >&2; exit 2; }
done
[ -f "$core/cores/arduino/Arduino.h" ] || { echo "$0: no Arduino AVR core at $core (install arduino-core-avr)" >&2; exit 2; }
[ -d "$sketch" ] || { echo "$0: $sketch is not a folder" >&2; exit 2; }
set -- "$sketch"/*.ino
[ -f "$1" ] || { echo "$0: no .ino file in $sketch" >&2; exit 2; }

coredir=$(dirname "$out")/arduino-core
mkdir -p "$coredir" "$work/sketch"
wire=$core/libraries/Wire/src
common="-mmcu=atmega2560 -DF_CPU=16000000L -DARDUINO=10807 -DARDUINO_AVR_MEGA2560 -DARDUINO_ARCH_AVR -Os -g
  -ffunction-sections -fdata-sections -flto -fno-fat-lto-objects -I$core/cores/arduino -I$core/variants/mega
  -I$wire -I$wire/utility -I$sketch"
cflags="$common -std=gnu11"
cxxflags="$common -std=gnu++11 -fpermissive -fno-exceptions -fno-threadsafe-statics -DDECIMAL_DIG=17"

fail() { echo "$0: $1 does not compile" >&2; exit 2; }
objects=""
# The core and Wire: built once, written under a temporary name so a broken build leaves no object.
for src in "$core"/cores/arduino/*.c "$core"/cores/arduino/*.cpp "$core"/cores/arduino/*.S "$wire"/Wire.cpp \
           "$wire"/utility/twi.c; do
  obj="$coredir/$(basename "$src").o"
  if [ ! -f "$obj" ]; then
    # (-w: the core's own warnings are not the sketch's to fix)
    case "$src" in
      *.c) "$cc" $cflags -w -c "$src" -o "$obj.$$.tmp" || fail "$src" ;;
      *.S) "$cc" $common -w -x assembler-with-cpp -c "$src" -o "$obj.$$.tmp" || fail "$src" ;;
      *) "$cxx" $cxxflags -w -c "$src" -o "$obj.$$.tmp" || fail "$src" ;;
    esac
    mv -f "$obj.$$.tmp" "$obj"  # (a build beside this one may have written it too: the same object)
  fi
  objects="$objects $obj"
done
# The sketch: each .ino as C++ after Arduino.h, and any .c / .cpp beside it.
for src in "$sketch"/*.ino "$sketch"/*.cpp "$sketch"/*.c; do
  [ -f "$src" ] || continue
  obj="$work/sketch/$(basename "$src").o"
  case "$src" in
    *.ino) { echo '#include <Arduino.h>'; echo "#line 1 \"$src\""; cat "$src"; } > "$work/sketch/$(basename "$src").cpp"
           "$cxx" $cxxflags -c "$work/sketch/$(basename "$src").cpp" -o "$obj" || fail "$src" ;;
    *.c) "$cc" $cflags -c "$src" -o "$obj" || fail "$src" ;;
    *) "$cxx" $cxxflags -c "$src" -o "$obj" || fail "$src" ;;
  esac
  objects="$objects $obj"
done
"$cc" -mmcu=atmega2560 -Os -flto -fuse-linker-plugin -Wl,--gc-sections -o "$out.$$.tmp" $objects -lm || fail "$sketch (link)"
mv -f "$out.$$.tmp" "$out"
