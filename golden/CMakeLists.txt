# dvp_golden: image comparison (pixelmatch semantics), diff images, the baseline
# manifest and store, check/update verdicts (golden.html is a reports page). Image + PNG
# (dvp::image) only: it never renders; the pipeline supplies the pictures.
add_library(dvp_golden STATIC
  src/compare.cpp
  src/manifest.cpp
  src/versions.cpp
  src/check.cpp)
add_library(dvp::golden ALIAS dvp_golden)
target_include_directories(dvp_golden PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dvp_golden PUBLIC dvp::image fmt::fmt PRIVATE dvp_options PkgConfig::TOMLPP)
