# render: off-screen images of a run (DESIGN.md, the rooms): OSMesa, libpng, FreeType, PLplot; the wave
# field and meshes from hydro/. Never Bullet, never the scenario.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
add_library(vesselsim_render
  png_file.cpp
  camera.cpp
  text_overlay.cpp
  chart_overlay.cpp
  renderer.cpp
  plot.cpp
  frame_writer.cpp)
add_library(vesselsim::render ALIAS vesselsim_render)
target_include_directories(vesselsim_render PUBLIC include)
target_link_libraries(vesselsim_render
  PUBLIC vesselsim_hydro
  PRIVATE Threads::Threads PkgConfig::OSMESA PkgConfig::PLPLOT PNG::PNG Freetype::Freetype vesselsim_warnings)
