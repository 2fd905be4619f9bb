# Explicit total-Lagrangian finite elements for the membrane (issue 4).
file(GLOB fem_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(softgrain_fem ${fem_sources})
add_library(softgrain::fem ALIAS softgrain_fem)
target_include_directories(softgrain_fem PUBLIC ${CMAKE_SOURCE_DIR}/libraries)
target_link_libraries(softgrain_fem PUBLIC softgrain::mesh Eigen3::Eigen OpenMP::OpenMP_CXX)
