# The web build (PHONG_WEB=ON, configured by scripts/web.sh with emcmake).

if(PHONG_TESTS)
  # GoogleTest from Debian's sources (package googletest), built with em++.
  set(PHONG_GTEST_SOURCE /usr/src/googletest CACHE PATH "GoogleTest's sources")
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  set(gtest_disable_pthreads ON CACHE BOOL "" FORCE)
  add_subdirectory(${PHONG_GTEST_SOURCE} googletest EXCLUDE_FROM_ALL)

  # The parser tests that need no GL and run no program, run under node.
  set(T ${CMAKE_SOURCE_DIR}/tests)
  add_executable(phong_web_tests ${T}/sm_test.cpp ${T}/rm_test.cpp ${T}/nfg_test.cpp ${T}/tga_test.cpp
                                 ${T}/sm_edit_test.cpp ${T}/numbers_test.cpp)
  target_include_directories(phong_web_tests PRIVATE ${CMAKE_SOURCE_DIR}/src ${T})
  target_link_libraries(phong_web_tests PRIVATE phong_formats gtest gtest_main)
  target_compile_definitions(phong_web_tests PRIVATE
    PHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PHONG_CORPUS_DIR="${CMAKE_SOURCE_DIR}/../shared/corpus"
    PHONG_BINARY="phong")  # support.h names it; none of these tests runs it
  # NODERAWFS: the tests read and write the host's files, as the native ones do.
  target_link_options(phong_web_tests PRIVATE -sNODERAWFS=1 -sEXIT_RUNTIME=1)
  # node 20's fetch breaks Emscripten 3.1.6's loader.
  add_test(NAME WebParsers COMMAND node --no-experimental-fetch $<TARGET_FILE:phong_web_tests>)
endif()

