cmake_minimum_required(VERSION 3.25)
project(vkray VERSION 0.1.0 DESCRIPTION "Vulkan compute ray tracer" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(dependencies)
include(warnings)
include(shaders)

# ---- Shaders: SPIR-V compiled at build time, embedded in the binary --------
vkray_add_shader(whitted SOURCE shaders/whitted.comp)
vkray_add_shader(debug SOURCE shaders/debug.comp)
vkray_add_shader(path SOURCE shaders/path.comp)
# a -D variant: the test kernel's workgroup size, shared with the test (tests/CMakeLists.txt)
set(VKRAY_RNG_TEST_GROUP_SIZE 32)
vkray_add_shader(rng_test SOURCE tests/shaders/rng_test.comp
                 DEFINES RNG_TEST_GROUP_SIZE=${VKRAY_RNG_TEST_GROUP_SIZE})
vkray_add_shader(primitives_test SOURCE tests/shaders/primitives_test.comp)
vkray_add_shader(sampling_test SOURCE tests/shaders/sampling_test.comp)
vkray_add_shader(bsdf_test SOURCE tests/shaders/bsdf_test.comp)
vkray_add_shader(motion_test SOURCE tests/shaders/motion_test.comp)
vkray_add_shader(texture_test SOURCE tests/shaders/texture_test.comp)
vkray_add_shader(environment_test SOURCE tests/shaders/environment_test.comp)
vkray_add_shader(fast_math_test SOURCE tests/shaders/fast_math_test.comp)
vkray_add_shader(raycast_bench SOURCE bench/shaders/raycast.comp)
vkray_add_shader(raycast_wide_bench SOURCE bench/shaders/raycast_wide.comp)
vkray_add_shader(raycast_rq_bench SOURCE bench/shaders/raycast_rq.comp)
vkray_embed_shaders(vkray_shaders)

# ---- The host library: everything but main() ---------------------------------
file(GLOB_RECURSE VKRAY_HOST_SOURCES CONFIGURE_DEPENDS host/*.cpp)
list(FILTER VKRAY_HOST_SOURCES EXCLUDE REGEX "host/app/main\\.cpp$|host/oiio/")
add_library(vkray_lib STATIC ${VKRAY_HOST_SOURCES})
target_include_directories(vkray_lib PUBLIC host shaders ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(vkray_lib PUBLIC VKRAY_VERSION="${PROJECT_VERSION}"
                                            GLM_FORCE_XYZW_ONLY)
target_link_libraries(vkray_lib PUBLIC
  vkray_shaders Vulkan::Vulkan glm::glm PNG::PNG nlohmann_json::nlohmann_json
  CLI11::CLI11 spdlog::spdlog Threads::Threads assimp::assimp PkgConfig::LUA pugixml::pugixml glfw
  ${CMAKE_DL_LIBS}) # dlopen: Open Image Denoise (render/oidn_library.h), the image module
# where core/image_codec.cpp looks for the module when it is not beside the executable
target_compile_definitions(vkray_lib PRIVATE VKRAY_IMAGE_MODULE_DIR="${CMAKE_BINARY_DIR}")
vkray_warnings(vkray_lib)

# ---- OpenImageIO, in a module loaded the first time it is needed ----------------
# (host/core/image_codec.h: linked into vkray, its 261 libraries cost 0.3 s at every start)
add_library(vkray_oiio MODULE host/oiio/oiio_codec.cpp)
target_include_directories(vkray_oiio PRIVATE host)
target_link_libraries(vkray_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(vkray_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
                                            CXX_VISIBILITY_PRESET hidden)
vkray_warnings(vkray_oiio)
# tinygltf's header-only implementation: its own warnings are not ours
set_source_files_properties(host/io/gltf_tinygltf.cpp PROPERTIES COMPILE_OPTIONS -w)

add_executable(vkray host/app/main.cpp)
target_link_libraries(vkray PRIVATE vkray_lib)
add_dependencies(vkray vkray_oiio) # beside it in the build folder
vkray_warnings(vkray)

# ---- Tests ----------------------------------------------------------------------
# They need GoogleTest (scripts/install-deps.sh --test); a render-only machine
# (scripts/install-deps.sh) builds vkray without them.
include(CTest)
if(BUILD_TESTING)
  find_package(GTest QUIET)
  if(GTest_FOUND)
    add_subdirectory(tests)
  else()
    message(STATUS "vkray: GoogleTest not found: the tests are not built "
                   "(scripts/install-deps.sh --test installs it; `make test` does)")
  endif()
endif()

# ---- Benchmarks (bench/README.md) ------------------------------------------------
option(VKRAY_BUILD_BENCH "Build vkray_bench (needs Embree 3)" ON)
if(VKRAY_BUILD_BENCH)
  find_package(embree 3 QUIET)
  if(embree_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "vkray: Embree 3 not found: vkray_bench is not built "
                   "(scripts/install-deps.sh --test installs libembree-dev; `make test` does)")
  endif()
endif()
