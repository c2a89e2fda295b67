# Google Benchmark programs (built by scripts, not run by the tests) and comparison scripts.
# bench_gui (the GUI edit-to-frame harness, its own main) needs the GUI: built only with
# FLEXTEACH_BUILD_GUI.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/bench_gui.cpp)
foreach(src IN LISTS bench_sources)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE flexteach::core benchmark::benchmark)
  flexteach_target_settings(${name})
  flexteach_use_pch(${name} core)
endforeach()
if(FLEXTEACH_BUILD_GUI)
  add_executable(bench_gui ${CMAKE_CURRENT_SOURCE_DIR}/bench_gui.cpp)
  set_target_properties(bench_gui PROPERTIES AUTOMOC ON AUTORCC ON)
  target_link_libraries(bench_gui PRIVATE flexteach::ui flexteach::resources)
  flexteach_target_settings(bench_gui)
endif()
