# scenario: what a run is asked to do, read from YAML, mesh and BEM files into plain spec structs with
# their source marks (DESIGN.md, the rooms). yaml-cpp, assimp, GeographicLib, libnetcdf and HDF5 stay private.
add_library(vesselsim_scenario
  input_error.cpp
  yaml_reader.cpp
  mesh_file.cpp
  scenario_loader.cpp
  scenario_overrides.cpp
  sweep_loader.cpp
  hydrodynamics_spec_reader.cpp
  capytaine_netcdf.cpp
  wamit_output.cpp)
add_library(vesselsim::scenario ALIAS vesselsim_scenario)
target_include_directories(vesselsim_scenario PUBLIC include)
target_link_libraries(vesselsim_scenario
  PUBLIC vesselsim_hydro vesselsim_controllers
  PRIVATE yaml-cpp assimp::assimp PkgConfig::GEOGRAPHICLIB vesselsim_warnings)  # GeographicLib: waypoints in metres
# Capytaine's NetCDF files (capytaine_netcdf.cpp). GLOBAL so that the tests can build such files
# through the C API themselves.
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET GLOBAL netcdf)
# HDF5 (under libnetcdf) only to switch off its error printing per thread (capytaine_netcdf.cpp).
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
target_link_libraries(vesselsim_scenario PRIVATE PkgConfig::NETCDF PkgConfig::HDF5)
