# vesselsim_board: the emulated Arduino Mega 2560 (simavr) and its parts (DESIGN.md, the rooms).
# simavr.pc requires a libelf.pc that Debian does not ship: find the shared library (it links libelf) directly.
find_library(SIMAVR_LIBRARY simavr REQUIRED)
find_path(SIMAVR_INCLUDE_DIR simavr/sim_avr.h REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(vesselsim_board STATIC
  avr_board.cpp
  firmware_elf.cpp
  hmc5883l.cpp
  servo_pulse_decoder.cpp
  uart_schedule.cpp)
add_library(vesselsim::board ALIAS vesselsim_board)
target_include_directories(vesselsim_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(vesselsim_board PRIVATE VESSELSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(vesselsim_board SYSTEM PRIVATE ${SIMAVR_INCLUDE_DIR})
target_link_libraries(vesselsim_board PRIVATE ${SIMAVR_LIBRARY} OpenSSL::Crypto vesselsim_warnings)
