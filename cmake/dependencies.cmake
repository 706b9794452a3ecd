# Every dependency is a Debian 12 package (scripts/install-deps.sh); no
# network access at configure time. These are the render set, which building
# vkray needs; the test set (GoogleTest, Embree: scripts/install-deps.sh --test)
# is looked for by tests/ and bench/, which are left out without it.
find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_package(glm REQUIRED)
find_package(OpenImageIO REQUIRED) # only in the image module (host/core/image_codec.h)
find_package(PNG REQUIRED)         # PNG output without it (host/core/png_file.h)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(assimp REQUIRED)
# Lua 5.4 (CS488 scene scripts): Debian's liblua5.4-dev has no CMake config
find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
# tinygltf: its header only (host/io/gltf_model.h says why)
find_package(TinyGLTF REQUIRED)
find_package(pugixml REQUIRED)
find_package(glfw3 3.3 REQUIRED) # the viewer's window (vkray view)

# Debian 12's OpenImageIO config lists /usr/include/opencv4 among its include
# directories, which exists only with libopencv-dev; drop directories that do
# not exist rather than install OpenCV.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    set(kept "")
    foreach(d IN LISTS dirs)
      if(EXISTS "${d}")
        list(APPEND kept "${d}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${kept}")
  endif()
endforeach()
