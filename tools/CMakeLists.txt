# The reproduction of the thesis's validation targets (used by the CLI and by tests).
add_library(helmsman_reproduce STATIC reproduce/reproduce.cpp)
target_include_directories(helmsman_reproduce PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/reproduce)
target_link_libraries(helmsman_reproduce PUBLIC helmsman_core helmsman_optimize PRIVATE waves_uhrin1976_kernel helmsman_fit)

# Least-squares polynomial fits (helmsman fit; tools/fit/README.md).
add_library(helmsman_fit STATIC fit/polyfit.cpp fit/fit_data.cpp)
target_include_directories(helmsman_fit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/fit)
target_link_libraries(helmsman_fit PUBLIC helmsman_core)

# Optimisation objectives from configuration (helmsman optimize; configs/optimize/README.md).
add_library(helmsman_optimize STATIC optimize/optimize.cpp)
target_include_directories(helmsman_optimize PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/optimize)
target_link_libraries(helmsman_optimize PUBLIC helmsman_core Boost::filesystem Threads::Threads)

add_executable(helmsman helmsman.cpp)
# helmsman optimize (tools/optimize_cmd.cpp)
target_sources(helmsman PRIVATE optimize_cmd.cpp)
target_link_libraries(helmsman PRIVATE helmsman_optimize)
target_link_libraries(helmsman PRIVATE helmsman_core helmsman_reproduce Boost::program_options)
target_compile_definitions(helmsman PRIVATE HELMSMAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# helmsman fit (tools/fit_cmd.cpp)
target_sources(helmsman PRIVATE fit_cmd.cpp)
target_link_libraries(helmsman PRIVATE helmsman_fit)
set_target_properties(helmsman PROPERTIES BUILD_RPATH "$ORIGIN/../lib" INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS helmsman RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS plot DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME helmsman-plot)

if(HELMSMAN_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
# Standard manoeuvres: metrics, IMO check, helmsman manoeuvre (tools/manoeuvre/README.md).
add_library(helmsman_manoeuvre STATIC manoeuvre/manoeuvre_metrics.cpp manoeuvre/manoeuvre_run.cpp manoeuvre/approach.cpp)
target_include_directories(helmsman_manoeuvre PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/manoeuvre)
target_link_libraries(helmsman_manoeuvre PUBLIC helmsman_core Boost::filesystem)
target_sources(helmsman PRIVATE manoeuvre/manoeuvre_cmd.cpp)
target_link_libraries(helmsman PRIVATE helmsman_manoeuvre)
