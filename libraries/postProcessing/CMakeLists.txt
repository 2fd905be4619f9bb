# softgrain::postProcessing: what the post-processing utilities compute (tip kinematics, bending
# angle, chamber volumes, element strain, the analytical bender), as a library so that tests call
# the computations directly.
file(GLOB postProcessing_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(softgrain_postProcessing ${postProcessing_sources})
add_library(softgrain::postProcessing ALIAS softgrain_postProcessing)
target_include_directories(softgrain_postProcessing PUBLIC ${CMAKE_SOURCE_DIR}/libraries)
target_link_libraries(softgrain_postProcessing PUBLIC softgrain::core softgrain::mesh softgrain::io Eigen3::Eigen)
