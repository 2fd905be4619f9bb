add_executable(packParticles packParticles.cpp PackingRequest.cpp CavitySurface.cpp ParticlePacker.cpp ContactSettings.cpp)
target_link_libraries(packParticles PRIVATE softgrain::core softgrain::mesh softgrain::dem softgrain::io OpenMP::OpenMP_CXX)
