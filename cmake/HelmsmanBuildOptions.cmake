# Build options of the Helmsman tree (not installed: out-of-tree plugins built with
# find_package(Helmsman) and helmsman_add_plugin get none of this).
#
#   HELMSMAN_WARNINGS  (ON)   -Wall -Wextra -Wpedantic and the useful extras, on every
#                             target of this tree (helmsman_apply_warnings below)
#   HELMSMAN_WERROR    (OFF)  with HELMSMAN_WARNINGS: -Werror as well (CI)
#   HELMSMAN_SANITIZE  ("")   e.g. "address,undefined": -fsanitize=... -fno-omit-frame-pointer
#                             on compile and link of every target, plugins and tests included
#   HELMSMAN_FUZZ      (OFF)  clang only, with HELMSMAN_SANITIZE: every target is also compiled
#                             with -fsanitize=fuzzer-no-link (coverage for libFuzzer) and the
#                             harnesses of tests/fuzz are linked with -fsanitize=fuzzer. The
#                             normal tests build and run in the same tree (one build for CI's
#                             sanitizer suite and its fuzz smoke run; tests/fuzz/README.md).
#   CMAKE_EXPORT_COMPILE_COMMANDS is ON (compile_commands.json in the build directory).

option(HELMSMAN_WARNINGS "Compile the Helmsman tree with -Wall -Wextra -Wpedantic and extras" ON)
option(HELMSMAN_WERROR "Treat warnings as errors (needs HELMSMAN_WARNINGS)" OFF)
set(HELMSMAN_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (empty: none)")
option(HELMSMAN_FUZZ "Instrument the tree for libFuzzer and build the tests/fuzz harnesses (clang)" OFF)
# ON unless the user set it (the cache entry CMake creates itself is empty).
if("${CMAKE_EXPORT_COMPILE_COMMANDS}" STREQUAL "")
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON CACHE BOOL "Write compile_commands.json" FORCE)
endif()

# The warning flags, kept in one interface target of this build (never exported).
add_library(helmsman_warnings INTERFACE)
if(HELMSMAN_WARNINGS)
  target_compile_options(helmsman_warnings INTERFACE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wnon-virtual-dtor -Woverloaded-virtual
      -Wcast-align -Wimplicit-fallthrough -Wformat=2>)
  if(HELMSMAN_WERROR)
    target_compile_options(helmsman_warnings INTERFACE $<$<COMPILE_LANGUAGE:CXX>:-Werror>)
  endif()
elseif(HELMSMAN_WERROR)
  message(WARNING "HELMSMAN_WERROR has no effect without HELMSMAN_WARNINGS")
endif()

# Sanitizers: global compile and link options, so that every target of the tree (the
# framework, the CLI, the plugins, the test plugins and the tests) is instrumented alike.
if(HELMSMAN_SANITIZE)
  if(NOT HELMSMAN_SANITIZE MATCHES "^[a-z_,-]+$")
    message(FATAL_ERROR "HELMSMAN_SANITIZE='${HELMSMAN_SANITIZE}': give a comma-separated list such as address,undefined")
  endif()
  add_compile_options(-fsanitize=${HELMSMAN_SANITIZE} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${HELMSMAN_SANITIZE})
  if(HELMSMAN_SANITIZE MATCHES "undefined")
    # A UBSan report fails the program instead of scrolling past.
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  message(STATUS "Helmsman: sanitizers ${HELMSMAN_SANITIZE}")
endif()

# libFuzzer: coverage instrumentation on every target. The coverage callbacks of the normal
# executables and of the plugins resolve to the sanitizer runtime's no-op definitions, so a
# sanitizer is required; only the harnesses link libFuzzer itself (tests/fuzz/CMakeLists.txt).
if(HELMSMAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HELMSMAN_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  if(NOT HELMSMAN_SANITIZE)
    message(FATAL_ERROR "HELMSMAN_FUZZ needs a sanitizer: add -DHELMSMAN_SANITIZE=address,undefined")
  endif()
  # Line tables (cheap) so that a finding's stack names files and lines.
  add_compile_options(-fsanitize=fuzzer-no-link -gline-tables-only)
  message(STATUS "Helmsman: libFuzzer instrumentation (fuzz harnesses in tests/fuzz)")
endif()

# helmsman_apply_warnings(DIR): links helmsman_warnings (PRIVATE) into every compiled target
# defined in DIR and the directories below it. Called once from the top-level CMakeLists.txt
# after all add_subdirectory() calls, so the per-directory CMakeLists.txt stay unchanged.
function(helmsman_apply_warnings dir)
  get_property(_targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${_targets})
    get_target_property(_type ${t} TYPE)
    if(_type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      target_link_libraries(${t} PRIVATE $<BUILD_INTERFACE:helmsman_warnings>)
    endif()
  endforeach()
  get_property(_subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(d ${_subdirs})
    helmsman_apply_warnings(${d})
  endforeach()
endfunction()
