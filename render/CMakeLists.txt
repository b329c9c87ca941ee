# dvp_render: Scene display list, figure composer, Cairo and OpenGL (OSMesa) backends,
# the project font through FreeType (DESIGN.md "render/").
# dvp_image (Image + PNG I/O) comes from image.cmake, written by the golden work.
include(${CMAKE_CURRENT_SOURCE_DIR}/image.cmake)

pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft cairo-svg cairo-pdf)
# OSMesa exports the whole GL API itself; linking libGL (glvnd) as well would route GL
# calls to a GLX dispatch that knows nothing of the OSMesa context.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Freetype REQUIRED)

set(DVP_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH
    "The one font every frame uses (Debian fonts-dejavu-core)")

add_library(dvp_render STATIC
  src/scene.cpp
  src/font.cpp
  src/compose.cpp
  src/camera.cpp
  src/hud.cpp
  src/ticks.cpp
  src/cairo_backend.cpp
  src/gl_context_osmesa.cpp
  src/gl_backend.cpp
  src/frame.cpp
  src/output.cpp
  src/paper_figures.cpp)
add_library(dvp::render ALIAS dvp_render)
target_include_directories(dvp_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(dvp_render PRIVATE DVP_FONT_FILE="${DVP_FONT_FILE}")
target_link_libraries(dvp_render PUBLIC dvp::record dvp::image
                      PRIVATE dvp_options PkgConfig::CAIRO PkgConfig::OSMESA Freetype::Freetype fmt::fmt)
