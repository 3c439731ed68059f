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
# Sweeps and Monte Carlo campaigns (helmsman sweep; tools/sweep/README.md), on threads and,
# when OpenMPI and Boost.MPI are installed (tools/setup installs them), on MPI ranks.
add_library(helmsman_sweep STATIC sweep/sweep.cpp)
target_include_directories(helmsman_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/sweep)
target_link_libraries(helmsman_sweep PUBLIC helmsman_core helmsman_optimize helmsman_manoeuvre Boost::filesystem)
target_sources(helmsman PRIVATE sweep_cmd.cpp)
target_link_libraries(helmsman PRIVATE helmsman_sweep)
find_package(MPI COMPONENTS CXX QUIET)
find_package(Boost 1.74 QUIET COMPONENTS mpi serialization)
if(MPI_CXX_FOUND AND Boost_MPI_FOUND)
  target_compile_definitions(helmsman PRIVATE HELMSMAN_WITH_MPI=1)
  target_link_libraries(helmsman PRIVATE Boost::mpi MPI::MPI_CXX)
  set(HELMSMAN_WITH_MPI ON CACHE INTERNAL "helmsman sweep runs under mpirun")
  message(STATUS "helmsman sweep: MPI (Boost.MPI over ${MPI_CXX_LIBRARY_VERSION_STRING})")
else()
  set(HELMSMAN_WITH_MPI OFF CACHE INTERNAL "helmsman sweep runs under mpirun")
  message(STATUS "helmsman sweep: no MPI found (threads only); install libboost-mpi-dev openmpi-bin")
endif()

# Standard manoeuvres: metrics, IMO check, helmsman manoeuvre (tools/manoeuvre/README.md).
add_library(helmsman_manoeuvre STATIC manoeuvre/manoeuvre_metrics.cpp manoeuvre/manoeuvre_run.cpp manoeuvre/approach.cpp)
target_include_directories(helmsman_manoeuvre PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/manoeuvre)
target_link_libraries(helmsman_manoeuvre PUBLIC helmsman_core Boost::filesystem)
target_sources(helmsman PRIVATE manoeuvre/manoeuvre_cmd.cpp)
target_link_libraries(helmsman PRIVATE helmsman_manoeuvre)
