# Qt resources (icons, examples) for the GUI. The .qrc is compiled into each executable that links
# flexteach::resources (an interface library), so the static-initialisation of the resources is
# never dropped by the linker. The core embeds the example projects on its own.
add_library(flexteach_resources INTERFACE)
target_sources(flexteach_resources INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/flexteach.qrc)
add_library(flexteach::resources ALIAS flexteach_resources)
