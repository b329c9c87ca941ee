# dvp_image: the RGBA8 raster every backend produces (Image) and its PNG reading and
# writing. Its own small target and include root, so golden/ compares pictures without
# seeing the renderer (docs/design.md#layers).
find_package(PNG REQUIRED)

add_library(dvp_image STATIC src/png.cpp)
add_library(dvp::image ALIAS dvp_image)
target_include_directories(dvp_image PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dvp_image PUBLIC dvp::base PRIVATE PNG::PNG dvp_options)
