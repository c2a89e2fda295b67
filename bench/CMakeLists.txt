# Google Benchmark programs (built by scripts, not run by the tests) and comparison scripts.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE flexteach::core benchmark::benchmark)
  flexteach_target_settings(${name})
endforeach()
