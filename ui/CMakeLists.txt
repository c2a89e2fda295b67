# flexteach::presenters — the presenters, view models and parameter tables: state and use of the
# core, off the GUI thread through BackgroundJob. QtCore, QtGui (QColor, QUndoStack) and
# QtConcurrent only: a presenter that includes a widget header does not compile (QtWidgets is not
# on its include path), and Architecture.Includes names the file and line.
# flexteach::ui — Qt Widgets + QCustomPlot: the views, the plot component, the controllers and
# MainWindow, on top of the presenters.
set(CMAKE_AUTOMOC ON)
set(presenter_dirs src/presenters src/params include/flexteach/ui/presenters
    include/flexteach/ui/params)
set(presenter_sources "")
foreach(dir IN LISTS presenter_dirs)
  file(GLOB_RECURSE found CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.hpp)
  list(APPEND presenter_sources ${found})
endforeach()
list(APPEND presenter_sources ${CMAKE_CURRENT_SOURCE_DIR}/include/flexteach/ui/plot/plot_spec.hpp)
add_library(flexteach_presenters STATIC ${presenter_sources})
target_include_directories(flexteach_presenters PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flexteach_presenters PUBLIC flexteach::core Qt6::Core Qt6::Gui
                      Qt6::Concurrent)
add_library(flexteach::presenters ALIAS flexteach_presenters)
flexteach_target_settings(flexteach_presenters)
flexteach_use_pch(flexteach_presenters qt_core)

file(GLOB_RECURSE ui_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp ${CMAKE_CURRENT_SOURCE_DIR}/include/*.hpp)
list(REMOVE_ITEM ui_sources ${presenter_sources})
add_library(flexteach_ui STATIC ${ui_sources})
target_include_directories(flexteach_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flexteach_ui PUBLIC flexteach::presenters Qt6::Widgets Qt6::Concurrent
                      Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
add_library(flexteach::ui ALIAS flexteach_ui)
flexteach_target_settings(flexteach_ui)
flexteach_use_pch(flexteach_ui qt)
