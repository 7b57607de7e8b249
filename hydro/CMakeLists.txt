# hydro: water and what it does to a hull. Eigen only (DESIGN.md, the rooms).
add_library(vesselsim_hydro
  geometry.cpp
  wave_field.cpp
  wave_sums.cpp
  linear_waves.cpp
  triangle_mesh.cpp
  hull_shapes.cpp
  mass_properties.cpp
  free_surface_clip.cpp
  hull_pressure.cpp
  cluster_clip.cpp
  hydrostatics.cpp
  added_mass.cpp
  hull_drag.cpp
  wind.cpp
  thruster.cpp
  water_quality_index.cpp
  water_quality.cpp
  panel_mesh.cpp
  rankine_panel_integrals.cpp
  free_surface_green_function.cpp
  finite_depth_green_function.cpp
  panel_method.cpp
  impulse_response.cpp
  state_space_fit.cpp
  radiation_memory.cpp
  hydrostatic_stiffness.cpp
  frequency_domain_rao.cpp
  wave_excitation.cpp)
add_library(vesselsim::hydro ALIAS vesselsim_hydro)
target_include_directories(vesselsim_hydro PUBLIC include)
target_link_libraries(vesselsim_hydro PUBLIC vesselsim_base Eigen3::Eigen PRIVATE vesselsim_warnings)

# The AVX2 builds of the wave sums (wave_sums.hpp) and of the cluster clipping (cluster_clip.hpp): only
# their own files get -mavx2 -mfma, and they run only on a CPU that has them.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64)$")
  target_sources(vesselsim_hydro PRIVATE wave_sums_avx2.cpp cluster_clip_avx2.cpp)
  set_source_files_properties(wave_sums_avx2.cpp cluster_clip_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  target_compile_definitions(vesselsim_hydro PRIVATE VESSELSIM_HAVE_AVX2_WAVE_SUMS)
  target_link_libraries(vesselsim_hydro PRIVATE PkgConfig::SLEEF)
endif()
