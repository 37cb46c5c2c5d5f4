# The spec-path fuzz target (SHAKER_FUZZ=ON, clang): scripts/fuzz.sh builds and runs it.
add_executable(shaker_spec_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/spec_fuzz.cpp)
target_link_libraries(shaker_spec_fuzz PRIVATE shaker_backends)
target_link_options(shaker_spec_fuzz PRIVATE -fsanitize=fuzzer)
