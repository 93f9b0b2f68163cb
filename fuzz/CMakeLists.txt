# libFuzzer targets for the pure parsers (clang only; enabled by -DPHONG_FUZZ=ON).
# The top level compiles everything with -fsanitize=fuzzer-no-link,address,undefined;
# only these executables link libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PHONG_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()

foreach(name rm sm em nfg tga obj gltf)
  add_executable(fuzz_${name} fuzz_${name}.cpp fuzz_common.h)
  target_link_libraries(fuzz_${name} PRIVATE phong_formats phong_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
