# softgrain::dem: particles, Hertz-Mindlin contact sub-models, neighbour search, walls and
# velocity-Verlet integration (docs/dem.md).
file(GLOB dem_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(softgrain_dem ${dem_sources})
add_library(softgrain::dem ALIAS softgrain_dem)
target_include_directories(softgrain_dem PUBLIC ${CMAKE_SOURCE_DIR}/libraries)
target_link_libraries(softgrain_dem PUBLIC softgrain::core OpenMP::OpenMP_CXX)
