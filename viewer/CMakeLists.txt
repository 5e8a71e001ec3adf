# meshview: GLFW window, OpenGL 3.3 core through libepoxy, Dear ImGui from Debian's libimgui.a.
# meshview_core holds what the tests drive without a display (camera, controls, session,
# picking, colour map, image files) and the renderer they run under Xvfb.
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(meshview_core STATIC
  camera.cpp
  controls.cpp
  curvature_colours.cpp
  image_file.cpp
  panel.cpp
  picking.cpp
  renderer.cpp
  session.cpp
  shading_normals.cpp
  window.cpp
)
target_compile_options(meshview_core PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshview_core PUBLIC meshpro_cli PkgConfig::GLFW PkgConfig::EPOXY PkgConfig::IMGUI PkgConfig::STB Threads::Threads)

add_executable(meshview main.cpp)
target_compile_options(meshview PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(meshview PRIVATE meshview_core meshpro_process)
set_target_properties(meshview PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS meshview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The gallery (scripts/gallery.sh): its animation is assembled by this small tool.
find_package(ZLIB REQUIRED)
add_executable(assemble_apng gallery/assemble_apng.cpp)
target_compile_options(assemble_apng PRIVATE ${MESHPRO_WARNINGS})
target_link_libraries(assemble_apng PRIVATE meshpro_approx ZLIB::ZLIB)
set_target_properties(assemble_apng PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_custom_target(gallery
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/gallery.sh ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/gallery
  DEPENDS meshpro meshview assemble_apng
  COMMENT "Rendering the gallery of every operation into ${PROJECT_BINARY_DIR}/gallery/index.html"
  USES_TERMINAL)
