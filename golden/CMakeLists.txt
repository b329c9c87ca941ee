# dvp_golden: image comparison (pixelmatch semantics), diff images, the baseline
# manifest and store, check/update runners and golden.html. Depends on Image + PNG
# (dvp::image) only: it never renders; the caller supplies the pictures.
add_library(dvp_golden STATIC
  src/compare.cpp
  src/manifest.cpp
  src/versions.cpp
  src/check.cpp)
add_library(dvp::golden ALIAS dvp_golden)
target_include_directories(dvp_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dvp_golden PUBLIC dvp::image fmt::fmt PRIVATE dvp_options PkgConfig::TOMLPP)

# dvp_golden_frames: the glue that turns a manifest case into a picture (simulate the
# scenario, render the step) and reports the machine's library versions. Used by
# `dvp golden check|update` and the golden test suite.
pkg_check_modules(GOLDEN_LIBS REQUIRED IMPORTED_TARGET cairo pixman-1 freetype2)
execute_process(COMMAND dpkg-query -W -f=\${Version} libosmesa6
                OUTPUT_VARIABLE DVP_MESA_VERSION ERROR_QUIET RESULT_VARIABLE mesa_rc)
if(NOT mesa_rc EQUAL 0 OR DVP_MESA_VERSION STREQUAL "")
  pkg_get_variable(DVP_MESA_VERSION osmesa version)
  set(DVP_MESA_VERSION "osmesa ${DVP_MESA_VERSION}")
endif()
add_library(dvp_golden_frames STATIC src/frames.cpp)
add_library(dvp::golden_frames ALIAS dvp_golden_frames)
target_link_libraries(dvp_golden_frames PUBLIC dvp::golden dvp::render dvp::sim
                      PRIVATE dvp_options PkgConfig::GOLDEN_LIBS fmt::fmt)
target_compile_definitions(dvp_golden_frames PRIVATE
  DVP_MESA_VERSION="${DVP_MESA_VERSION}"
  DVP_FONT_FILE="${DVP_FONT_FILE}"
  DVP_GOLDEN_MANIFEST="${CMAKE_CURRENT_SOURCE_DIR}/manifest.toml")
