# The boat's Arduino Mega sketch, built with avr-gcc and Debian's Arduino core by
# tools/build_firmware.sh (not by the host compiler). Without the AVR toolchain the target is absent
# and the firmware-in-the-loop tests skip, saying why.
find_program(VESSELSIM_AVR_GCC avr-gcc)
set(VESSELSIM_ARDUINO_CORE /usr/share/arduino/hardware/arduino/avr/cores/arduino/Arduino.h)
set(VESSELSIM_FIRMWARE_ELF ${CMAKE_BINARY_DIR}/firmware/paper_autopilot.elf CACHE INTERNAL "the shipped sketch's ELF")
if(VESSELSIM_AVR_GCC AND EXISTS ${VESSELSIM_ARDUINO_CORE})
  file(GLOB sketch_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/paper_autopilot/*)
  add_custom_command(OUTPUT ${VESSELSIM_FIRMWARE_ELF}
    COMMAND sh ${PROJECT_SOURCE_DIR}/tools/build_firmware.sh ${CMAKE_CURRENT_SOURCE_DIR}/paper_autopilot
            ${VESSELSIM_FIRMWARE_ELF} ${CMAKE_BINARY_DIR}/firmware/paper_autopilot.build
    DEPENDS ${sketch_sources} ${PROJECT_SOURCE_DIR}/tools/build_firmware.sh
    COMMENT "Building the Arduino Mega sketch firmware/paper_autopilot with avr-gcc")
  add_custom_target(vesselsim_firmware ALL DEPENDS ${VESSELSIM_FIRMWARE_ELF})
else()
  message(STATUS "avr-gcc or the Arduino AVR core not found: firmware/ not built, its tests will skip")
endif()
