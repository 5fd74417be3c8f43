# Benchmark (not a test): cmake --build build --target bench
add_executable(damBreakBench damBreakBench.cpp)
target_link_libraries(damBreakBench PRIVATE sph)
target_compile_definitions(damBreakBench PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_custom_target(bench COMMAND damBreakBench DEPENDS damBreakBench USES_TERMINAL)

# The pair-loop ceiling of the machine (not a test): build/tests/benchmarks/pairLoopCeiling
add_executable(pairLoopCeiling pairLoopCeiling.cpp)
target_link_libraries(pairLoopCeiling PRIVATE sph)
