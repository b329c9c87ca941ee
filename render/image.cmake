# dvp_image: PNG reading and writing for dvp::render::Image (render/include/dvp/render/png.hpp).
# Its own small target so golden/ can depend on Image + PNG without linking the renderer
# (docs/design.md#layers: golden depends on Image only). Included from render/CMakeLists.txt.
find_package(PNG REQUIRED)

add_library(dvp_image STATIC ${CMAKE_CURRENT_LIST_DIR}/src/png.cpp)
add_library(dvp::image ALIAS dvp_image)
target_include_directories(dvp_image PUBLIC ${CMAKE_CURRENT_LIST_DIR}/include)
target_link_libraries(dvp_image PUBLIC dvp::base PRIVATE PNG::PNG dvp_options)
