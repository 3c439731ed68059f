# The application library helmsman_app: the verbs as functions with typed options and
# results (tools/app; issue 13) and the parts they are built from: optimisation objectives
# from configuration (optimize/, configs/optimize/README.md), least-squares polynomial fits
# (fit/, tools/fit/README.md), standard manoeuvres, metrics and the IMO check (manoeuvre/,
# tools/manoeuvre/README.md), sweeps and Monte Carlo campaigns (sweep/, tools/sweep/README.md)
# and the reproduction of the thesis's validation targets (reproduce/). It is used by the
# CLI below, by python/ and by tests/. Every .cpp of these folders belongs to it (the glob is
# checked at each build).
file(GLOB HELMSMAN_APP_SOURCES CONFIGURE_DEPENDS app/*.cpp optimize/*.cpp fit/*.cpp manoeuvre/*.cpp sweep/*.cpp
     reproduce/*.cpp)
add_library(helmsman_app STATIC ${HELMSMAN_APP_SOURCES})
set_target_properties(helmsman_app PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Headers are included as "app/run.hpp"; the parts' own folders stay on the path for the
# includes of today ("optimize.hpp", "sweep.hpp", ...).
target_include_directories(helmsman_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/optimize
                           ${CMAKE_CURRENT_SOURCE_DIR}/fit ${CMAKE_CURRENT_SOURCE_DIR}/manoeuvre
                           ${CMAKE_CURRENT_SOURCE_DIR}/sweep ${CMAKE_CURRENT_SOURCE_DIR}/reproduce)
# manoeuvre/ reads the hull's rudder joint as the steering actuators do (plugins/rudder_servo).
target_include_directories(helmsman_app PRIVATE ${CMAKE_SOURCE_DIR}/plugins/rudder_servo)
target_link_libraries(helmsman_app PUBLIC helmsman_core Boost::filesystem Threads::Threads)
target_compile_definitions(helmsman_app PRIVATE HELMSMAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The names of the libraries it replaces (tests/, python/, tests/fuzz/ and tests/bench/ link them).
foreach(part optimize fit manoeuvre sweep reproduce)
  add_library(helmsman_${part} ALIAS helmsman_app)
endforeach()

# The CLI build/bin/helmsman: tools/cli (main.cpp, the verb table verbs.cpp, one file per verb).
file(GLOB HELMSMAN_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
add_executable(helmsman ${HELMSMAN_CLI_SOURCES})
target_link_libraries(helmsman PRIVATE helmsman_app helmsman_core Boost::program_options)
target_compile_definitions(helmsman PRIVATE HELMSMAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(helmsman PROPERTIES BUILD_RPATH "$ORIGIN/../lib" INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS helmsman RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS plot DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME helmsman-plot)

# helmsman sweep and optimize --restarts run on threads and, when OpenMPI and Boost.MPI are
# installed (tools/setup installs them), on MPI ranks (sweep/dealer.hpp). Only the CLI is built
# with MPI: the library never includes dealer.hpp (tools/app/dealing.hpp).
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

