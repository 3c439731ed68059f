# Fuzz harnesses of the loaders (tests/fuzz/README.md).
#
# Every harness fuzz_<name>.cpp is built twice over one object library:
#   fuzz_<name>_replay  a small main() (replay_main.cpp) that runs the harness once on each
#                       file given; built in every build, so that ctest replays the
#                       regression inputs (regressions/<name>/) and the seed corpus in the
#                       GCC build too (test fuzz_replay_<name>);
#   fuzz_<name>         the libFuzzer binary (-fsanitize=fuzzer), with HELMSMAN_FUZZ only;
#                       tools/fuzz runs it.
# The seed corpora (seeds/<name>/ in this build directory) are generated from configs/,
# hulls/ and the plugins' data by make_corpus.py; none is committed.

set(HELMSMAN_FUZZ_HARNESSES config urdf csv set plugin)
set(HELMSMAN_FUZZ_SEEDS ${CMAKE_CURRENT_BINARY_DIR}/seeds)

add_library(fuzz_support STATIC fuzz_support.cpp)
target_link_libraries(fuzz_support PUBLIC helmsman_core)
target_include_directories(fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fuzz_support PUBLIC
  HELMSMAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HELMSMAN_PLUGIN_DIR="${HELMSMAN_PLUGIN_OUTPUT_DIR}")

foreach(h ${HELMSMAN_FUZZ_HARNESSES})
  add_library(fuzz_${h}_harness OBJECT fuzz_${h}.cpp)
  target_link_libraries(fuzz_${h}_harness PUBLIC fuzz_support)
endforeach()
target_link_libraries(fuzz_config_harness PUBLIC helmsman_optimize)
target_link_libraries(fuzz_csv_harness PUBLIC
  helmsman_slopes_kernel helmsman_famic_kernel helmsman_fit helmsman_reproduce)

# Seeds: configs/**/*.yaml, hulls/*/*.{yaml,urdf}, configs/**/*.csv and plugins/*/data/*.csv,
# --set arguments taken from a scenario, and cut-down copies of a built plugin library.
file(GLOB_RECURSE _fuzz_seed_sources CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/configs/*.yaml ${CMAKE_SOURCE_DIR}/configs/*.csv
  ${CMAKE_SOURCE_DIR}/hulls/*.yaml ${CMAKE_SOURCE_DIR}/hulls/*.urdf
  ${CMAKE_SOURCE_DIR}/plugins/*/data/*.csv)
add_custom_command(OUTPUT ${HELMSMAN_FUZZ_SEEDS}/stamp
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.py --source ${CMAKE_SOURCE_DIR}
          --plugin $<TARGET_FILE:test_plugin_good> --out ${HELMSMAN_FUZZ_SEEDS}
  DEPENDS make_corpus.py ${_fuzz_seed_sources} test_plugin_good
  COMMENT "Fuzz seed corpora in ${HELMSMAN_FUZZ_SEEDS}")
add_custom_target(fuzz_seeds ALL DEPENDS ${HELMSMAN_FUZZ_SEEDS}/stamp)

# Every plugin of the tree (the harnesses load the whole plugin directory).
set(_fuzz_plugins)
file(GLOB _plugin_lists ${CMAKE_SOURCE_DIR}/plugins/*/CMakeLists.txt)
foreach(f ${_plugin_lists})
  file(STRINGS ${f} _adds REGEX "^ *helmsman_add_plugin\\([a-z0-9_]+")
  foreach(a ${_adds})
    string(REGEX REPLACE "^ *helmsman_add_plugin\\(([a-z0-9_]+).*" "\\1" _name "${a}")
    if(TARGET ${_name})
      list(APPEND _fuzz_plugins ${_name})
    endif()
  endforeach()
endforeach()

# The harnesses load whatever the plugin directory holds; tools/fuzz builds this target
# (keeping going past a plugin that does not compile) before the harnesses.
add_custom_target(fuzz_plugins)
if(_fuzz_plugins)
  add_dependencies(fuzz_plugins ${_fuzz_plugins})
endif()

foreach(h ${HELMSMAN_FUZZ_HARNESSES})
  add_executable(fuzz_${h}_replay replay_main.cpp)
  target_link_libraries(fuzz_${h}_replay PRIVATE fuzz_${h}_harness)
  set_target_properties(fuzz_${h}_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_dependencies(fuzz_${h}_replay fuzz_seeds)
  if(HELMSMAN_FUZZ)
    add_executable(fuzz_${h})
    target_link_libraries(fuzz_${h} PRIVATE fuzz_${h}_harness)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${h} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    add_dependencies(fuzz_${h} fuzz_seeds)
  endif()
  # Every input that ever crashed, hung or leaked (regressions/<name>/), and the seeds.
  add_test(NAME fuzz_replay_${h}
    COMMAND fuzz_${h}_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h} ${HELMSMAN_FUZZ_SEEDS}/${h})
  # Leak checking on (ASan builds; ignored elsewhere): the harnesses free what they load.
  set_tests_properties(fuzz_replay_${h} PROPERTIES LABELS fuzz TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1")
endforeach()
