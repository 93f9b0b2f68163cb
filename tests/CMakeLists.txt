find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB PHONG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(phong_tests ${PHONG_TEST_SOURCES})
target_include_directories(phong_tests PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_sources(phong_tests PRIVATE ${CMAKE_SOURCE_DIR}/src/app/fly_camera.cpp
                                   ${CMAKE_SOURCE_DIR}/src/app/live_scene.cpp)
target_link_libraries(phong_tests PRIVATE phong_gpu phong_shading phong_scene GTest::gtest GTest::gtest_main phong_warnings)
target_compile_definitions(phong_tests PRIVATE
  PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PHONG_CORPUS_DIR="${CMAKE_SOURCE_DIR}/../shared/corpus"
  PHONG_BINARY="$<TARGET_FILE:phong>")
add_dependencies(phong_tests phong phong_make_assets)
gtest_discover_tests(phong_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 300)

add_test(NAME InstallLayout COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
