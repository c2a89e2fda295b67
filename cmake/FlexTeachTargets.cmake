# ---- Toolchain helpers (docs/build.md) ----------------------------------------------------------
# ccache when present: a rebuilt tree (a fresh clone, CI on the same machine, a switched branch)
# compiles from the cache in the user's cache folder. Paths are relative to the source root
# (CCACHE_BASEDIR), so another clone of the same commit hits too; the sloppiness is what ccache
# needs to cache compilations with precompiled headers (-fpch-preprocess below). Depend mode:
# ccache hashes the dependency file the compiler writes anyway (-MD) instead of running the
# preprocessor first, so a cold cache costs (almost) nothing over a plain compile.
option(FLEXTEACH_CCACHE "Compile through ccache when it is installed" ON)
find_program(FLEXTEACH_CCACHE_PROGRAM ccache)
if(FLEXTEACH_CCACHE AND FLEXTEACH_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env
      "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
      "CCACHE_DEPEND=1"
      "CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}" ${FLEXTEACH_CCACHE_PROGRAM})
  set(FLEXTEACH_USING_CCACHE ON)
endif()

# A faster linker when present: mold, else lld (GNU ld takes seconds per test executable).
option(FLEXTEACH_FAST_LINKER "Link with mold or lld when present" ON)
if(FLEXTEACH_FAST_LINKER)
  include(CheckLinkerFlag)
  foreach(linker mold lld)
    check_linker_flag(CXX -fuse-ld=${linker} FLEXTEACH_HAVE_LD_${linker})
    if(FLEXTEACH_HAVE_LD_${linker})
      add_link_options(-fuse-ld=${linker})
      break()
    endif()
  endforeach()
endif()

# Unity builds: each target compiles its sources in batches (one translation unit per batch), so
# the templates of Eigen, nlohmann/json and GoogleTest are instantiated and optimised once per
# batch instead of once per file — the largest part of a fresh build after the precompiled
# headers (docs/build.md). Names with internal linkage must therefore be unique within a target;
# shared helpers live in one header instead of a copy per file.
option(FLEXTEACH_UNITY "Unity (jumbo) builds of FlexTeach's targets" ON)
set(FLEXTEACH_UNITY_BATCH 8 CACHE STRING "Source files per unity translation unit")
if(FLEXTEACH_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${FLEXTEACH_UNITY_BATCH})
endif()

# Test translation units without optimisation: a test's own code (assertions, fixtures, reference
# values) runs for microseconds, while the code under test is in the libraries, which keep the
# build type's flags. -O0 halves the compile time of the test TUs (37 % of a fresh build/) and
# more under the sanitizers (docs/build.md).
option(FLEXTEACH_TEST_O0 "Compile the test sources at -O0 (the libraries keep their flags)" ON)

# Per-target build settings: warnings and sanitizers are applied to FlexTeach's own targets only,
# never globally, so third-party headers and Qt's generated code are not affected.
function(flexteach_target_settings target)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    return()
  endif()
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(FLEXTEACH_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(FLEXTEACH_USING_CCACHE AND FLEXTEACH_PCH)
    target_compile_options(${target} PRIVATE -fpch-preprocess)
  endif()
  if(FLEXTEACH_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer
                                            -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
endfunction()

# Executables that start hundreds of times in the tests (one process per test, and the CLI the
# CLI tests run) link without PIE: a sanitized PIE test executable carries ~900,000 dynamic
# relocations (ASan's global descriptors, vtables), which cost ~6,000 page faults and 0.1–0.15 s
# at every start (docs/build.md). Not for Qt executables: Qt's data symbols must not be copied
# into a non-PIE executable (copy relocations break Qt's protected visibility).
function(flexteach_fast_start target)
  target_link_options(${target} PRIVATE -no-pie)
endfunction()

# One static library per core area: flexteach_<area>, alias flexteach::<area>. Sources are the
# .cpp files under core/src/<area>/; public headers live in core/include/flexteach/<area>/.
function(flexteach_add_area area)
  cmake_parse_arguments(ARG "" "" "DEPS;EXTERNAL" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/*.cpp)
  set(target flexteach_${area})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    set(scope PUBLIC)
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
    set(scope INTERFACE)
  endif()
  foreach(dep IN LISTS ARG_DEPS)
    target_link_libraries(${target} ${scope} flexteach::${dep})
  endforeach()
  target_link_libraries(${target} ${scope} ${ARG_EXTERNAL})
  target_compile_features(${target} ${scope} cxx_std_20)
  add_library(flexteach::${area} ALIAS ${target})
  flexteach_target_settings(${target})
  if(sources)
    flexteach_use_pch(${target} core)
  endif()
endfunction()

# Tests of one area: every .cpp under tests/<dir>/ becomes one GoogleTest executable. PCH: the
# precompiled-header group (default test; test_ui uses qt_test).
function(flexteach_add_test_dir name dir)
  cmake_parse_arguments(ARG "" "PCH" "LIBS" ${ARGN})
  if(NOT ARG_PCH)
    set(ARG_PCH test)
  endif()
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FLEXTEACH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  flexteach_target_settings(${name})
  if(FLEXTEACH_SANITIZE)
    # GCC 12 reports a false -Wmaybe-uninitialized inside <regex> at -O1 with the sanitizers.
    target_compile_options(${name} PRIVATE -Wno-maybe-uninitialized)
    # Tests that repeat a costly study for statistics run fewer repetitions under the sanitizers.
    target_compile_definitions(${name} PRIVATE FLEXTEACH_SANITIZED=1)
  endif()
  if(FLEXTEACH_TEST_O0)
    target_compile_options(${name} PRIVATE -O0)
  endif()
  if(ARG_PCH STREQUAL "test")
    flexteach_fast_start(${name})
  endif()
  flexteach_use_pch(${name} ${ARG_PCH})
  # The label names the executable: scripts/common.sh's test cache keys on it.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name} ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1")
endfunction()

# ---- Build speed (docs/build.md) ---------------------------------------------------------------
# Precompiled headers: the third-party headers that dominate a fresh build (Eigen, nlohmann/json,
# GoogleTest, Qt + QCustomPlot, CLI11) are parsed once per group instead of once per translation
# unit. Each group is compiled in one small carrier library; every target of the group reuses
# that PCH (REUSE_FROM), so a build tree compiles each group's PCH exactly once.
option(FLEXTEACH_PCH "Precompiled headers for the heavy third-party headers" ON)

set(flexteach_pch_std <algorithm> <array> <cmath> <complex> <cstdint> <functional> <limits>
    <map> <memory> <optional> <string> <string_view> <utility> <vector>)
set(flexteach_pch_groups core test cli qt_core qt qt_test)
set(flexteach_pch_core_headers ${flexteach_pch_std} <Eigen/Core> <Eigen/Dense>
    <tl/expected.hpp> <nlohmann/json.hpp>)
set(flexteach_pch_test_headers ${flexteach_pch_core_headers} <gtest/gtest.h>)
set(flexteach_pch_cli_headers ${flexteach_pch_core_headers} <CLI/CLI.hpp>)
set(flexteach_pch_qt_core_headers ${flexteach_pch_core_headers} <QObject> <QString>
    <QtConcurrent/QtConcurrentRun>)  # the presenters: no widget header
set(flexteach_pch_qt_headers ${flexteach_pch_core_headers} <qcustomplot.h>
    <QtConcurrent/QtConcurrent>)
set(flexteach_pch_qt_test_headers ${flexteach_pch_qt_headers} <gtest/gtest.h> <QtTest/QTest>
    <QtTest/QSignalSpy>)

# The libraries whose include paths a shared group's PCH is built with.
function(flexteach_pch_group_libs group out)
  set(libs Eigen3::Eigen nlohmann_json::nlohmann_json tl::expected)
  if(group STREQUAL "test")
    list(APPEND libs GTest::gtest)
  endif()
  set(${out} ${libs} PARENT_SCOPE)
endfunction()

# flexteach_use_pch(<target> <group>)
# - core, test: shared. The group's PCH is compiled once, in a small carrier library, and every
#   target of the group reuses it (REUSE_FROM). These targets are non-PIC static libraries and
#   executables without Qt, so their flags match the carrier's (gcc refuses a PCH built with other
#   -fpic/-fpie settings; -Winvalid-pch makes that an error under -Werror, never a silent miss).
# - cli, qt_core, qt, qt_test: the target's own PCH. Qt imposes -fPIC on libraries and -fPIE on
#   executables, so one carrier could not serve both; each of these groups has one or two targets.
function(flexteach_use_pch target group)
  if(NOT FLEXTEACH_PCH)
    return()
  endif()
  # GCC 12 loses the system-header status of libstdc++'s code inlined through a PCH, so its known
  # false positives inside <string> (GCC PR 105329/105651: memcpy "out of bounds" in operator+)
  # become errors under -Werror. Without the PCH the same sources build warning-free; the
  # sanitizer build checks bounds at run time.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-restrict
                                             -Wno-stringop-overflow -Wno-stringop-overread)
  endif()
  if(NOT group MATCHES "^(core|test)$")
    target_precompile_headers(${target} PRIVATE ${flexteach_pch_${group}_headers})
    return()
  endif()
  set(carrier flexteach_pch_${group})
  flexteach_pch_group_libs(${group} libs)
  if(NOT TARGET ${carrier})
    set(src ${PROJECT_BINARY_DIR}/pch/${carrier}.cpp)
    file(WRITE ${src} "// Carrier of the ${group} precompiled header (cmake/FlexTeachTargets.cmake).\n")
    add_library(${carrier} STATIC ${src})
    target_link_libraries(${carrier} PRIVATE ${libs})
    target_precompile_headers(${carrier} PRIVATE ${flexteach_pch_${group}_headers})
    flexteach_target_settings(${carrier})
    if(FLEXTEACH_SANITIZE AND group STREQUAL "test")
      target_compile_options(${carrier} PRIVATE -Wno-maybe-uninitialized)
    endif()
    if(FLEXTEACH_TEST_O0 AND group STREQUAL "test")
      target_compile_options(${carrier} PRIVATE -O0)  # as the tests that reuse it
    endif()
  endif()
  # The headers' include paths, so a TU that includes them itself finds them; nothing is linked.
  foreach(lib IN LISTS libs)
    target_include_directories(${target} SYSTEM PRIVATE
                               $<TARGET_PROPERTY:${lib},INTERFACE_INCLUDE_DIRECTORIES>)
  endforeach()
  target_precompile_headers(${target} REUSE_FROM ${carrier})
endfunction()
