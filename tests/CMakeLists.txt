find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB PHONG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(phong_tests ${PHONG_TEST_SOURCES})
target_include_directories(phong_tests PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_sources(phong_tests PRIVATE ${CMAKE_SOURCE_DIR}/src/app/error_overlay.cpp
                                   ${CMAKE_SOURCE_DIR}/src/app/fly_camera.cpp
                                   ${CMAKE_SOURCE_DIR}/src/app/live_scene.cpp
                                   ${CMAKE_SOURCE_DIR}/src/app/panel_ui.cpp
                                   ${CMAKE_SOURCE_DIR}/src/app/progress.cpp
                                   ${CMAKE_SOURCE_DIR}/src/app/scene_editor.cpp
                                   ${CMAKE_SOURCE_DIR}/src/app/viewer.cpp)
# libavformat decodes the videos render writes; forkpty (libutil) gives render a terminal.
target_link_libraries(phong_tests PRIVATE phong_gpu phong_shading phong_scene GTest::gtest
  GTest::gtest_main PkgConfig::PHONG_AV PkgConfig::PHONG_ARCHIVE util phong_warnings)
# GCC 12 at -O3 warns falsely inside libstdc++ when a test fills an empty std::vector by insert
# (-Wstringop-overflow, -Warray-bounds on memmove/memset of a zero-sized region).
target_compile_options(phong_tests PRIVATE
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-stringop-overflow -Wno-array-bounds>)
target_compile_definitions(phong_tests PRIVATE
  PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PHONG_CORPUS_DIR="${CMAKE_SOURCE_DIR}/../shared/corpus"
  PHONG_BINARY="$<TARGET_FILE:phong>")
add_dependencies(phong_tests phong phong_make_assets)
gtest_discover_tests(phong_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 300)

add_test(NAME InstallLayout COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
