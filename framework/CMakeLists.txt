# The framework core: interfaces, configuration, plugin loading, simulation, output.
add_library(helmsman_core SHARED
  src/config.cpp
  src/errors.cpp
  src/geometry.cpp
  src/plugin.cpp
  src/builtins.cpp
  src/scenario.cpp
  src/simulator.cpp
  src/output.cpp
  src/json.cpp
  src/hdf5_output.cpp
  src/optim.cpp)
target_include_directories(helmsman_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(helmsman_core PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(helmsman_core
  PUBLIC Eigen3::Eigen yaml-cpp Boost::filesystem ${CMAKE_DL_LIBS} Threads::Threads
  PRIVATE ${urdfdom_LIBRARIES} console_bridge::console_bridge tinyxml NLopt::nlopt PkgConfig::HDF5)
target_compile_features(helmsman_core PUBLIC cxx_std_17)
# FindPluginData: from the installed library to the installed data (<prefix>/share/helmsman).
file(RELATIVE_PATH HELMSMAN_LIB_TO_DATA ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}
     ${CMAKE_INSTALL_PREFIX}/${HELMSMAN_DATA_SUBDIR})
target_compile_definitions(helmsman_core PRIVATE HELMSMAN_LIB_TO_DATA="${HELMSMAN_LIB_TO_DATA}"
  HELMSMAN_VERSION="${PROJECT_VERSION}")
set_target_properties(helmsman_core PROPERTIES OUTPUT_NAME helmsman EXPORT_NAME helmsman_core)
# The name out-of-tree code links (find_package(Helmsman)); the same name in this tree.
add_library(Helmsman::helmsman_core ALIAS helmsman_core)
# Exported as Helmsman::helmsman_core (HelmsmanTargets, see the top-level CMakeLists.txt).
# Only the PUBLIC dependencies (Eigen, yaml-cpp, Boost.Filesystem, dl, Threads) reach users.
install(TARGETS helmsman_core EXPORT HelmsmanTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/helmsman DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
