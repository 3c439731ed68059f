# plugins/waves_uhrin1976 — the thesis wave generator (ForceModel `waves_uhrin1976`).
#
#   wave_model.hpp / wave_model.cpp   framework-independent kernel (C++17 standard library only)
#   waves_plugin.cpp                  the plugin: YAML parameters -> kernel
#   test/test_waves.cpp               GoogleTest unit tests of the kernel

add_library(waves_uhrin1976_kernel STATIC wave_model.cpp)
target_include_directories(waves_uhrin1976_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_SOURCE_DIR}/framework/include)  # helmsman/random.hpp (header only)
target_compile_features(waves_uhrin1976_kernel PUBLIC cxx_std_17)

helmsman_add_plugin(waves_uhrin1976 waves_plugin.cpp)
target_link_libraries(waves_uhrin1976 PRIVATE waves_uhrin1976_kernel)

if(HELMSMAN_BUILD_TESTS)
  add_executable(test_waves_uhrin1976 test/test_waves.cpp)
  target_link_libraries(test_waves_uhrin1976 PRIVATE waves_uhrin1976_kernel GTest::gtest_main)
  gtest_discover_tests(test_waves_uhrin1976)
endif()
target_include_directories(waves_uhrin1976 PRIVATE ${CMAKE_SOURCE_DIR}/plugins/linear_3dof)  # hull_signals.hpp
