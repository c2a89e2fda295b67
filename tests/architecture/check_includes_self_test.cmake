# Architecture.IncludesSelfTest: cmake/CheckIncludes.cmake must fail, naming file and line, on a
# small tree that breaks each of its rules once (an undeclared area, Qt in the core, a widget
# header in a presenter, one through a flexteach/ui header in a parameter table), and pass on the
# same tree without them. Run: cmake -DSOURCE_DIR=<root> -DWORK_DIR=<scratch> -P <this file>.
cmake_minimum_required(VERSION 3.25)
set(tree ${WORK_DIR}/check_includes_fixture)
file(REMOVE_RECURSE ${tree})
file(WRITE ${tree}/core/CMakeLists.txt
     "flexteach_add_area(alpha EXTERNAL x)\nflexteach_add_area(beta DEPS\n  alpha)\n")
file(WRITE ${tree}/core/src/beta/ok.cpp "#include \"flexteach/alpha/a.hpp\"\n")
file(WRITE ${tree}/qtwidgets/QDialog "")
file(WRITE ${tree}/qtwidgets/QWidget "")
file(WRITE ${tree}/ui/include/flexteach/ui/views/dialog.hpp "#pragma once\n#include <QDialog>\n")
file(WRITE ${tree}/ui/src/presenters/fine.cpp "#include <QObject>\n#include <QString>\n")

function(run_check expect_fail out)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${tree}
                          -DQT_WIDGETS_INCLUDE_DIR=${tree}/qtwidgets
                          -P ${SOURCE_DIR}/cmake/CheckIncludes.cmake
                  RESULT_VARIABLE rc OUTPUT_VARIABLE o ERROR_VARIABLE e)
  if(expect_fail AND rc EQUAL 0)
    message(FATAL_ERROR "the check passed a tree that breaks its rules:\n${o}${e}")
  elseif(NOT expect_fail AND NOT rc EQUAL 0)
    message(FATAL_ERROR "the check failed a clean tree:\n${o}${e}")
  endif()
  set(${out} "${o}${e}" PARENT_SCOPE)
endfunction()

run_check(FALSE clean)

file(WRITE ${tree}/core/src/alpha/up.cpp "// alpha may not use beta\n#include \"flexteach/beta/b.hpp\"\n")
file(WRITE ${tree}/core/include/flexteach/alpha/qt.hpp "#pragma once\n#include <QString>\n")
file(WRITE ${tree}/ui/src/presenters/bad.cpp "#include <QObject>\n#include <QWidget>\n")
file(WRITE ${tree}/ui/src/params/table.cpp "#include \"flexteach/ui/views/dialog.hpp\"\n")
run_check(TRUE broken)
string(REGEX REPLACE "[ \t\r\n]+" " " broken "${broken}")  # message() wraps long lines
foreach(expected
    "4 violation"
    "core/src/alpha/up.cpp:2: area 'alpha' includes 'flexteach/beta/b.hpp' but does not declare 'beta'"
    "core/include/flexteach/alpha/qt.hpp:2: the core includes the Qt header 'QString'"
    "ui/src/presenters/bad.cpp:2: a presenter includes the QtWidgets header 'QWidget'"
    "ui/src/params/table.cpp:1: a presenter includes 'flexteach/ui/views/dialog.hpp', which includes the QtWidgets header QDialog")
  string(FIND "${broken}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected \"${expected}\" in the check's output:\n${broken}")
  endif()
endforeach()
message(STATUS "CheckIncludes fails on each broken rule and passes the clean tree")
