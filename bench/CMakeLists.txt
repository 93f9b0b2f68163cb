find_package(benchmark REQUIRED)
find_package(tinyobjloader REQUIRED)

# NFG parser against tinyobjloader on the same million-vertex mesh.
add_executable(phong_bench_nfg nfg_bench.cpp)
target_link_libraries(phong_bench_nfg PRIVATE phong_formats benchmark::benchmark
  benchmark::benchmark_main tinyobjloader::tinyobjloader phong_warnings)
