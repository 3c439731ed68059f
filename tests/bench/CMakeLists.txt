# The benchmarks (tools/bench/README.md; tools/bench/run runs them all). Added by the
# top-level CMakeLists.txt, after find_package(benchmark), when HELMSMAN_BUILD_BENCHMARKS.

# bench_rk4: integration steps per second through the plugin path (PluginHost + Scenario +
# Simulate) against hand-written loops of the same equations: the linear Mariner with its
# servo, and the nonlinear Chislett Mariner with its servo and the turning-circle law (also
# against a loop around the nonlinear_3dof plugin's own hull code, compiled in here).
# The FEA case's hand-written loop calls the plugins' physics kernels directly (hdgras.hpp,
# rbmeas.hpp, the SLOPES kernel library, the speed laws).
add_executable(bench_rk4 bench_rk4.cpp
  ${CMAKE_SOURCE_DIR}/plugins/nonlinear_3dof/nonlinear_3dof.cpp
  ${CMAKE_SOURCE_DIR}/plugins/guidance_ras_speed/speed_laws.cpp)
target_link_libraries(bench_rk4 PRIVATE helmsman_core helmsman_slopes_kernel benchmark::benchmark)
target_include_directories(bench_rk4 PRIVATE
  ${CMAKE_SOURCE_DIR}/plugins/nonlinear_3dof ${CMAKE_SOURCE_DIR}/plugins/linear_3dof
  ${CMAKE_SOURCE_DIR}/plugins/guidance_ras_heading ${CMAKE_SOURCE_DIR}/plugins/sensor_range_bearing
  ${CMAKE_SOURCE_DIR}/plugins/guidance_ras_speed ${CMAKE_SOURCE_DIR}/plugins/interaction_slopes)
target_compile_definitions(bench_rk4 PRIVATE
  HELMSMAN_BENCH_PLUGIN_DIR="${HELMSMAN_PLUGIN_OUTPUT_DIR}"
  HELMSMAN_BENCH_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/mariner_servo.yaml"
  HELMSMAN_BENCH_NONLINEAR_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/mariner_nonlinear_turn.yaml"
  HELMSMAN_BENCH_NONLINEAR_HULL="${CMAKE_SOURCE_DIR}/hulls/mariner_nonlinear/mariner_nonlinear.yaml"
  HELMSMAN_BENCH_FEA_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/fea_two_ships.yaml"
  HELMSMAN_BENCH_SLOPES_DIR="${CMAKE_SOURCE_DIR}/plugins/interaction_slopes/data")
set_target_properties(bench_rk4 PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  BUILD_RPATH "$ORIGIN/../lib")
# The plugin path loads these libraries at run time: build them with the benchmark.
add_dependencies(bench_rk4 linear_3dof rudder_servo nonlinear_3dof manoeuvres propulsion_first_order_delay
  sensor_range_bearing interaction_slopes guidance_ras_heading guidance_ras_speed monitor_collision)

# bench_optimize: the 400-trial FEA optimisation (BOXPLX) and one FEA cost evaluation.
add_executable(bench_optimize bench_optimize.cpp)
target_link_libraries(bench_optimize PRIVATE helmsman_core helmsman_optimize benchmark::benchmark)
target_compile_definitions(bench_optimize PRIVATE
  HELMSMAN_BENCH_PLUGIN_DIR="${HELMSMAN_PLUGIN_OUTPUT_DIR}"
  HELMSMAN_BENCH_FEA="${CMAKE_SOURCE_DIR}/configs/optimize/fea_approach.yaml")
set_target_properties(bench_optimize PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  BUILD_RPATH "$ORIGIN/../lib")

# CI: every benchmark in smoke mode (a few iterations, the agreement checks, no timing
# targets), as ctest -L bench_smoke. The full suite with its table: tools/bench/run.
if(HELMSMAN_BUILD_TESTS)
  add_test(NAME bench_smoke
           COMMAND ${CMAKE_SOURCE_DIR}/tools/bench/run --smoke --build ${CMAKE_BINARY_DIR})
  set_tests_properties(bench_smoke PROPERTIES LABELS bench_smoke TIMEOUT 600)
endif()
