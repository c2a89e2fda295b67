# The Qt-free core. Each area is a static library; flexteach::core links them all.
# Dependencies between areas are declared here, once.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)  # MATLAB .mat export (io/export)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)  # FRF estimation (excitation)
flexteach_add_area(common EXTERNAL tl::expected)
flexteach_add_area(trajectory DEPS common EXTERNAL Eigen3::Eigen)
flexteach_add_area(lti DEPS common EXTERNAL Eigen3::Eigen)
flexteach_add_area(belt DEPS lti)
flexteach_add_area(compensation DEPS belt trajectory lti)
flexteach_add_area(simulation DEPS lti belt)
flexteach_add_area(excitation DEPS common lti belt simulation trajectory EXTERNAL Eigen3::Eigen PkgConfig::FFTW3)
flexteach_add_area(analysis DEPS simulation belt trajectory compensation)
flexteach_add_area(identification DEPS belt simulation analysis EXTERNAL Eigen3::Eigen)
flexteach_add_area(laplace DEPS common lti EXTERNAL Eigen3::Eigen)
flexteach_add_area(tuning DEPS common trajectory)
flexteach_add_area(arm DEPS laplace trajectory lti)
flexteach_add_area(io DEPS common trajectory belt compensation arm excitation EXTERNAL nlohmann_json::nlohmann_json
  PkgConfig::MATIO)
flexteach_add_area(storage DEPS common io EXTERNAL SQLite::SQLite3 nlohmann_json::nlohmann_json)
flexteach_add_area(pipeline DEPS io storage tuning trajectory belt compensation simulation analysis arm laplace excitation
  identification)

add_library(flexteach_core INTERFACE)
target_link_libraries(flexteach_core INTERFACE flexteach::common flexteach::trajectory
  flexteach::lti flexteach::belt flexteach::compensation flexteach::simulation
  flexteach::analysis flexteach::laplace flexteach::arm flexteach::io flexteach::storage
  flexteach::tuning flexteach::identification flexteach::pipeline flexteach::excitation)
add_library(flexteach::core ALIAS flexteach_core)

configure_file(include/flexteach/common/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/flexteach/common/version.hpp @ONLY)
target_include_directories(flexteach_common INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The example projects, embedded in the io library (the default project is the belt paper's case).
file(GLOB example_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/examples/*.json)
set(embedded_header ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_examples.hpp)
list(JOIN example_files "|" example_files_arg)  # ';' would split the shell command
add_custom_command(OUTPUT ${embedded_header}
  COMMAND ${CMAKE_COMMAND} -DOUT=${embedded_header} -DFILES=${example_files_arg}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedExamples.cmake
  DEPENDS ${example_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedExamples.cmake
  COMMENT "Embedding example projects" VERBATIM)
target_sources(flexteach_io PRIVATE ${embedded_header})
target_include_directories(flexteach_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
