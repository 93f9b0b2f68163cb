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
  add_executable(phong_web_tests ${T}/sm_test.cpp ${T}/rm_test.cpp ${T}/em_test.cpp ${T}/nfg_test.cpp
                                 ${T}/tga_test.cpp ${T}/sm_edit_test.cpp ${T}/numbers_test.cpp)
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

# Dear ImGui with its GLFW and OpenGL3 backends, from Debian's sources of it (scripts/web.sh
# fetches them with apt-get source): Debian's libimgui-dev has no core sources.
set(PHONG_IMGUI_SOURCE "${CMAKE_BINARY_DIR}/imgui-src/imgui-1.86+ds" CACHE PATH "Dear ImGui's sources")
set(I ${PHONG_IMGUI_SOURCE})
add_library(phong_web_imgui STATIC ${I}/imgui.cpp ${I}/imgui_draw.cpp ${I}/imgui_tables.cpp
            ${I}/imgui_widgets.cpp ${I}/backends/imgui_impl_glfw.cpp ${I}/backends/imgui_impl_opengl3.cpp)
target_include_directories(phong_web_imgui SYSTEM PUBLIC ${I})
# WebGL2 is GL ES 3 (the backend would take Emscripten for ES 2).
target_compile_definitions(phong_web_imgui PUBLIC IMGUI_IMPL_OPENGL_ES3)

# The page: the renderer, the viewer's input and its panel on WebGL2 (OpenGL ES 3.0) through
# Emscripten's GLFW. No EGL context (context.cpp), no pixel buffer readback (frame_readback.cpp).
file(GLOB PHONG_WEB_GPU_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/gpu/*.cpp)
list(REMOVE_ITEM PHONG_WEB_GPU_SOURCES ${CMAKE_SOURCE_DIR}/src/gpu/context.cpp
  ${CMAKE_SOURCE_DIR}/src/gpu/frame_readback.cpp)
add_library(phong_web_gpu STATIC ${PHONG_WEB_GPU_SOURCES})
target_link_libraries(phong_web_gpu PUBLIC phong_scene phong_shading phong_web_imgui PRIVATE phong_warnings)

set(A ${CMAKE_SOURCE_DIR}/src/app)
add_executable(phong_web ${CMAKE_SOURCE_DIR}/src/web/main.cpp ${A}/viewer.cpp ${A}/fly_camera.cpp ${A}/panel_ui.cpp
               ${A}/live_scene.cpp ${A}/scene_editor.cpp ${A}/error_overlay.cpp)
target_include_directories(phong_web PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(phong_web PRIVATE phong_web_gpu phong_warnings)
# build-web/ is the site: index.html, phong.js, phong.wasm and phong.data (scenes and shaders).
set_target_properties(phong_web PROPERTIES OUTPUT_NAME phong RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_options(phong_web PRIVATE
  -sUSE_GLFW=3 -sUSE_WEBGL2=1 -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  # Keeps the drawn frame in the canvas for whoever reads it back (tests, screenshots).
  -sGL_TESTING=1
  # index.html writes an opened folder into the memory file system and calls phong_open.
  "-sEXPORTED_RUNTIME_METHODS=['FS','ccall']"
  "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/scenes@/scenes"
  "SHELL:--preload-file ${CMAKE_SOURCE_DIR}/shaders@/shaders")
# The preloaded files are packed at link time: a changed scene or shader links again.
file(GLOB_RECURSE PHONG_WEB_DATA CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/* ${CMAKE_SOURCE_DIR}/shaders/*)
set_property(TARGET phong_web APPEND PROPERTY LINK_DEPENDS ${CMAKE_SOURCE_DIR}/web/index.html ${PHONG_WEB_DATA})
add_custom_command(TARGET phong_web POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/web/index.html ${CMAKE_BINARY_DIR}/index.html)
