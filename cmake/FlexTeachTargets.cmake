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
  if(FLEXTEACH_SANITIZE)
    target_compile_options(${target} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer
                                            -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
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
endfunction()

# Tests of one area: every .cpp under tests/<dir>/ becomes one GoogleTest executable.
function(flexteach_add_test_dir name dir)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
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
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen;LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/lsan.supp;UBSAN_OPTIONS=print_stacktrace=1")
endfunction()
