# Benchmarks, run by hand (each script or source file says how); built on request only:
#   cmake --build build --target femBenchmark demSettlingBenchmark
# The executables go to build/benchmarks/.

# The membrane's throughput (docs/performance-fem.md) and the CalculiX bilayer driver.
add_executable(femBenchmark EXCLUDE_FROM_ALL fem/femBenchmark.cpp)
target_link_libraries(femBenchmark PRIVATE softgrain::fem)

# The LIGGGHTS comparison driver (docs/performance-dem.md; benchmarks/dem/runSettlingBenchmark.sh).
add_executable(demSettlingBenchmark EXCLUDE_FROM_ALL dem/demSettlingBenchmark.cpp)
target_link_libraries(demSettlingBenchmark PRIVATE softgrain::dem)

set_target_properties(femBenchmark demSettlingBenchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/benchmarks)
