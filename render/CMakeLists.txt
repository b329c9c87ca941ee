# dvp_render: Scene display list, figure composer, Cairo and OpenGL backends, the project
# font through FreeType (docs/design.md#drawing).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft cairo-svg cairo-pdf pixman-1)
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
  src/cairo_loader.cpp
  src/gl_loader.cpp
  src/frame.cpp
  src/output.cpp
  src/paper_figures.cpp)
add_library(dvp::render ALIAS dvp_render)
target_include_directories(dvp_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(dvp_render PRIVATE DVP_FONT_FILE="${DVP_FONT_FILE}")
target_link_libraries(dvp_render PUBLIC dvp::record dvp::image
                      PRIVATE dvp_options dvp::plugin Freetype::Freetype fmt::fmt)

# libdvp_cairo.so (src/cairo_plugin.hpp): the Cairo backend beside dvp, so only a command
# that draws loads Cairo and the 14 libraries it brings. Its own copy of the font code,
# as the GL providers have.
add_library(dvp_cairo MODULE src/cairo_backend.cpp src/font.cpp)
target_include_directories(dvp_cairo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src
                           ${PROJECT_SOURCE_DIR}/image/include)
target_compile_definitions(dvp_cairo PRIVATE DVP_FONT_FILE="${DVP_FONT_FILE}")
target_link_libraries(dvp_cairo PRIVATE dvp::base dvp_options PkgConfig::CAIRO Freetype::Freetype fmt::fmt)
target_link_options(dvp_cairo PRIVATE -Wl,--as-needed ${dvp_plugin_link_checks})
set_target_properties(dvp_cairo PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${DVP_PLUGIN_DIR})
# Calls between the plugin's own functions bind directly, as they did inside dvp: with
# interposition allowed, a Fig. 4 frame took 6 % longer (bench/render_frame.cpp).
target_compile_options(dvp_cairo PRIVATE -fno-semantic-interposition)
add_dependencies(dvp_render dvp_cairo)  # whatever draws can find it

# The GL providers (src/gl_plugin.hpp): the drawing code on one context provider each,
# as plugins beside dvp, so only a GL frame loads Mesa (and llvmpipe's libLLVM). EGL on
# Mesa's surfaceless platform when libEGL is here (OSMesa is gone from Mesa 25.1), and
# OSMesa while it exists; the default is EGL when both are built. The plugins carry their
# own copy of the font and dash code (font.cpp, scene.cpp) instead of linking dvp_render.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
find_package(OpenGL COMPONENTS OpenGL EGL)
function(dvp_add_gl_provider name context_source)
  add_library(dvp_gl_${name} MODULE src/gl_backend.cpp src/font.cpp src/scene.cpp ${context_source})
  target_include_directories(dvp_gl_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src
                             ${PROJECT_SOURCE_DIR}/image/include)
  target_compile_definitions(dvp_gl_${name} PRIVATE DVP_FONT_FILE="${DVP_FONT_FILE}")
  target_link_libraries(dvp_gl_${name} PRIVATE dvp::base dvp_options Freetype::Freetype fmt::fmt ${ARGN})
  target_link_options(dvp_gl_${name} PRIVATE -Wl,--as-needed ${dvp_plugin_link_checks})
  set_target_properties(dvp_gl_${name} PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${DVP_PLUGIN_DIR})
  add_dependencies(dvp_render dvp_gl_${name})  # whatever draws can find it
endfunction()
set(DVP_GL_PROVIDERS "")
if(OpenGL_EGL_FOUND AND OpenGL_OpenGL_FOUND)
  # glvnd's libOpenGL dispatches to the driver EGL made current.
  dvp_add_gl_provider(egl src/gl_context_egl.cpp OpenGL::EGL OpenGL::OpenGL)
  list(APPEND DVP_GL_PROVIDERS egl)
endif()
if(OSMESA_FOUND)
  # OSMesa exports the whole GL API itself; linking libGL (glvnd) as well would route GL
  # calls to a GLX dispatch that knows nothing of the OSMesa context.
  dvp_add_gl_provider(osmesa src/gl_context_osmesa.cpp PkgConfig::OSMESA)
  list(APPEND DVP_GL_PROVIDERS osmesa)
endif()
if(NOT DVP_GL_PROVIDERS)
  message(FATAL_ERROR "No GL provider: install libegl-dev and libegl-mesa0 (or libosmesa6-dev)")
endif()
list(GET DVP_GL_PROVIDERS 0 DVP_GL_DEFAULT_PROVIDER)
set(DVP_GL_PROVIDERS ${DVP_GL_PROVIDERS} PARENT_SCOPE)
set(DVP_GL_DEFAULT_PROVIDER ${DVP_GL_DEFAULT_PROVIDER} PARENT_SCOPE)
message(STATUS "GL providers: ${DVP_GL_PROVIDERS} (default ${DVP_GL_DEFAULT_PROVIDER})")
target_compile_definitions(dvp_render PRIVATE DVP_GL_DEFAULT_PROVIDER="${DVP_GL_DEFAULT_PROVIDER}")
