# libFuzzer targets (clang only: configure with CMAKE_CXX_COMPILER=clang++ and BENDLAB_FUZZ=ON; scripts/fuzz
# does it). Built with AddressSanitizer and UndefinedBehaviorSanitizer.
add_executable(obj_reader_fuzzer obj_reader_fuzzer.cpp)
target_link_libraries(obj_reader_fuzzer PRIVATE bendlab_mesh)
target_compile_options(obj_reader_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(obj_reader_fuzzer PRIVATE -fsanitize=fuzzer)
