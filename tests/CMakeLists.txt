include(GoogleTest)

# One GoogleTest executable per core area: tests/core/<area>/*.cpp -> test_<area>, linked to that
# area's library (and what its tests need besides), so each area builds and tests on its own.
set(test_extra_simulation flexteach::compensation)
set(test_extra_analysis flexteach::belt)
# The log-import corpus replay builds measurements too; the import's checks are tested against
# compare's (analysis) for the same rule.
set(test_extra_io flexteach::storage flexteach::analysis)
file(GLOB area_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/core/*)
foreach(dir IN LISTS area_dirs)
  if(IS_DIRECTORY ${dir})
    get_filename_component(area ${dir} NAME)
    if(TARGET flexteach::${area})
      flexteach_add_test_dir(test_${area} ${dir} LIBS flexteach::${area} ${test_extra_${area}})
    else()
      flexteach_add_test_dir(test_${area} ${dir} LIBS flexteach::core)
    endif()
  endif()
endforeach()

# The command-line tools, run as a user would (exit codes, JSON on stdout, CSV files).
flexteach_add_test_dir(test_cli ${CMAKE_CURRENT_SOURCE_DIR}/app LIBS flexteach::pipeline)
if(TARGET test_cli)
  target_compile_definitions(test_cli PRIVATE FLEXTEACH_CLI="$<TARGET_FILE:flexteach-cli>")
  add_dependencies(test_cli flexteach-cli)
endif()

# GUI tests on the offscreen platform.
if(FLEXTEACH_BUILD_GUI)
  flexteach_add_test_dir(test_ui ${CMAKE_CURRENT_SOURCE_DIR}/ui
                         LIBS flexteach::ui flexteach::resources Qt6::Test PCH qt_test)
  if(TARGET test_ui)
    set_target_properties(test_ui PROPERTIES AUTOMOC ON AUTORCC ON)
    target_compile_definitions(test_ui PRIVATE FLEXTEACH_GUI="$<TARGET_FILE:flexteach>")
    add_dependencies(test_ui flexteach)
  endif()
endif()

# Architecture: core areas include only the areas they declare, the core is Qt-free, presenters
# include no QtWidgets header (cmake/CheckIncludes.cmake).
set(qt_widgets_dir "")
if(FLEXTEACH_BUILD_GUI)
  get_target_property(qt_widgets_dirs Qt6::Widgets INTERFACE_INCLUDE_DIRECTORIES)
  foreach(dir IN LISTS qt_widgets_dirs)
    if(dir MATCHES "/QtWidgets$")
      set(qt_widgets_dir ${dir})
    endif()
  endforeach()
endif()
add_test(NAME Architecture.Includes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DQT_WIDGETS_INCLUDE_DIR=${qt_widgets_dir}
                 -P ${PROJECT_SOURCE_DIR}/cmake/CheckIncludes.cmake)
add_test(NAME Architecture.IncludesSelfTest
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_includes_self_test.cmake)
