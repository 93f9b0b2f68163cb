cmake_minimum_required(VERSION 3.25)
project(phong VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(PHONG_WERROR "Treat warnings as errors (CI turns it on; a user's build warns only)" OFF)
option(PHONG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PHONG_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(PHONG_BENCH "Build benchmarks" OFF)
option(PHONG_TESTS "Build tests" ON)
option(PHONG_WEB "Build for the browser with Emscripten (scripts/web.sh): the parsers and their tests for node" OFF)

include(GNUInstallDirs)

add_library(phong_warnings INTERFACE)
target_compile_options(phong_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${PHONG_WERROR}>:-Werror>
  # GCC 12 reports false -Wrestrict positives inside std::string's operator+ at -O3 (GCC PR 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

if(PHONG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PHONG_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

if(PHONG_WEB)
  # Host headers come from a folder of links (glm, stb, tinygltf, tinyobjloader, nlohmann): never
  # /usr/include itself, whose glibc headers would shadow Emscripten's libc.
  set(PHONG_WEB_INCLUDE "${CMAKE_BINARY_DIR}/include" CACHE PATH "Links to the host's header-only libraries")
  add_library(glm::glm INTERFACE IMPORTED)
  target_include_directories(glm::glm INTERFACE ${PHONG_WEB_INCLUDE})
  # Exceptions are off by default in Emscripten (a throw aborts); the parsers' libraries throw.
  add_compile_options(-fwasm-exceptions)
  add_link_options(-fwasm-exceptions -sALLOW_MEMORY_GROWTH=1)
else()
  find_package(glm REQUIRED)
  find_package(CLI11 CONFIG REQUIRED)
endif()

# Pure parsers: text or bytes in, plain structs and diagnostics out.
file(GLOB PHONG_FORMATS_SOURCES CONFIGURE_DEPENDS src/formats/*.cpp)
add_library(phong_formats STATIC ${PHONG_FORMATS_SOURCES})
target_include_directories(phong_formats PUBLIC src)
target_link_libraries(phong_formats PUBLIC glm::glm PRIVATE phong_warnings)

# IDs and paths resolved into a Scene; light motion.
file(GLOB PHONG_SCENE_SOURCES CONFIGURE_DEPENDS src/scene/*.cpp)
add_library(phong_scene STATIC ${PHONG_SCENE_SOURCES})
target_link_libraries(phong_scene PUBLIC phong_formats PRIVATE phong_warnings)

# The lighting model in plain C++: the reference the GPU output is tested against.
file(GLOB PHONG_SHADING_SOURCES CONFIGURE_DEPENDS src/shading/*.cpp)
add_library(phong_shading STATIC ${PHONG_SHADING_SOURCES})
target_link_libraries(phong_shading PUBLIC phong_scene PRIVATE phong_warnings)

# The web build shares the libraries above; what else it builds is in web/.
if(PHONG_WEB)
  if(PHONG_TESTS)
    enable_testing()
  endif()
  add_subdirectory(web)
  return()
endif()

# Every GL call lives here: EGL/GLFW contexts, RAII handles, the renderer, PNG output (it follows
# shading/'s light plans and clusters).
find_package(PkgConfig REQUIRED)
pkg_check_modules(PHONG_GL REQUIRED IMPORTED_TARGET egl glesv2 glfw3 stb)
# Dear ImGui with its GLFW and OpenGL3 backends built in: the viewer's panel.
pkg_check_modules(PHONG_IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB PHONG_GPU_SOURCES CONFIGURE_DEPENDS src/gpu/*.cpp)
add_library(phong_gpu STATIC ${PHONG_GPU_SOURCES})
target_link_libraries(phong_gpu PUBLIC phong_scene phong_shading PkgConfig::PHONG_IMGUI
  PRIVATE PkgConfig::PHONG_GL phong_warnings ${CMAKE_DL_LIBS})

# FFmpeg's libraries: render --frames into MP4 (H.264), WebM (VP9) and GIF (a palette made by
# libavfilter from the frames); spng: PNG frames at a fast level.
pkg_check_modules(PHONG_AV REQUIRED IMPORTED_TARGET libavformat libavcodec libavfilter libswscale
  libavutil spng)
# libarchive: phong share packs a scene's files as a .zip.
pkg_check_modules(PHONG_ARCHIVE REQUIRED IMPORTED_TARGET libarchive)
find_package(Threads REQUIRED)
file(GLOB PHONG_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(phong ${PHONG_APP_SOURCES})
target_include_directories(phong PRIVATE src)
target_link_libraries(phong PRIVATE phong_gpu phong_scene CLI11::CLI11 PkgConfig::PHONG_AV
  PkgConfig::PHONG_ARCHIVE Threads::Threads phong_warnings)
target_compile_definitions(phong PRIVATE PHONG_VERSION="${PROJECT_VERSION}")

# The engine's shaders and bundled scenes travel beside the binary in the build tree.
add_custom_target(phong_data ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/shaders ${CMAKE_BINARY_DIR}/shaders
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/scenes ${CMAKE_BINARY_DIR}/scenes
  COMMENT "Copying shaders and scenes")
add_dependencies(phong phong_data)

install(TARGETS phong RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/phong/shaders)
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/phong/scenes)
# The page as one file, where scripts/web.sh has built it: phong share writes scenes into it.
install(FILES ${CMAKE_SOURCE_DIR}/build-web/phong.html DESTINATION ${CMAKE_INSTALL_DATADIR}/phong OPTIONAL)

# Generator of the bundled scenes' meshes and textures.
file(GLOB PHONG_TOOL_SOURCES CONFIGURE_DEPENDS tools/*.cpp)
if(PHONG_TOOL_SOURCES)
  add_executable(phong_make_assets ${PHONG_TOOL_SOURCES})
  target_link_libraries(phong_make_assets PRIVATE phong_formats phong_shading phong_warnings)
endif()

if(PHONG_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PHONG_FUZZ)
  add_subdirectory(fuzz)
endif()
if(PHONG_BENCH)
  add_subdirectory(bench)
endif()
