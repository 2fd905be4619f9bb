add_executable(packParticles packParticles.cpp PackingRequest.cpp CavitySurface.cpp ParticlePacker.cpp)
target_link_libraries(packParticles PRIVATE softgrain::core softgrain::mesh softgrain::dem softgrain::io softgrain::coupling OpenMP::OpenMP_CXX)
