find_package(benchmark REQUIRED)
find_package(tinyobjloader REQUIRED)

# NFG parser against tinyobjloader on the same million-vertex mesh.
add_executable(phong_bench_nfg nfg_bench.cpp)
target_link_libraries(phong_bench_nfg PRIVATE phong_formats benchmark::benchmark
  benchmark::benchmark_main tinyobjloader::tinyobjloader phong_warnings)

# CPU time of the clustered light assignment, by number of lights.
add_executable(phong_bench_clusters cluster_bench.cpp)
target_include_directories(phong_bench_clusters PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(phong_bench_clusters PRIVATE phong_shading benchmark::benchmark phong_warnings)

# Frame time of lit scenes against the same scenes unlit, by number of lights.
add_executable(phong_bench_render render_bench.cpp)
target_include_directories(phong_bench_render PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(phong_bench_render PRIVATE phong_gpu phong_scene benchmark::benchmark
  phong_warnings)
target_compile_definitions(phong_bench_render PRIVATE PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The same frames counted in instructions under callgrind (bench/render_instructions.sh).
include(CheckIncludeFileCXX)
check_include_file_cxx(valgrind/callgrind.h PHONG_HAVE_CALLGRIND_H)
if(PHONG_HAVE_CALLGRIND_H)
  add_executable(phong_bench_render_count render_count.cpp)
  target_include_directories(phong_bench_render_count PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(phong_bench_render_count PRIVATE phong_gpu phong_scene phong_warnings)
  target_compile_definitions(phong_bench_render_count PRIVATE
    PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# Post effects: frames with each effect against the frame without, and each effect's passes alone.
add_executable(phong_bench_effects effects_bench.cpp)
target_include_directories(phong_bench_effects PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(phong_bench_effects PRIVATE phong_gpu phong_scene benchmark::benchmark
  phong_warnings)
target_compile_definitions(phong_bench_effects PRIVATE PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
