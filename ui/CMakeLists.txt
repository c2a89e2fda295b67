# flexteach::ui — Qt Widgets + QCustomPlot: presenters, views, the plot component.
set(CMAKE_AUTOMOC ON)
file(GLOB_RECURSE ui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE ui_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp)
add_library(flexteach_ui STATIC ${ui_sources} ${ui_headers})
target_include_directories(flexteach_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flexteach_ui PUBLIC flexteach::core Qt6::Widgets Qt6::Concurrent
                      Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
add_library(flexteach::ui ALIAS flexteach_ui)
flexteach_target_settings(flexteach_ui)
flexteach_use_pch(flexteach_ui qt)
