# vkray_bench: benchmarks, not tests (they print JSON figures and never fail
# on speed). The raycast kernel (shaders/raycast.comp) is registered in the
# root CMakeLists.txt, before the shaders are embedded.
#
# Embree 3 is the baseline: Debian 12's libembree-dev (3.13) installs
# embree-config.cmake with the imported target `embree`; the root
# CMakeLists.txt finds it and adds this folder only when it is there.

add_executable(vkray_bench
  main.cpp
  accel_structure.cpp
  build_bench.cpp
  cornell_bench.cpp
  cpu_raycast.cpp
  denoise_bench.cpp
  embree_raycast.cpp
  first_sample_bench.cpp
  gpu_raycast.cpp
  lanes_bench.cpp
  mitsuba_child.cpp
  raycast_bench.cpp
  rays.cpp
  render_bench.cpp
  rq_bench.cpp
  rq_raycast.cpp
  scenes.cpp
  targets.cpp
  terrain_path_bench.cpp
  wide_bench.cpp
  wide_bvh.cpp
  wide_raycast.cpp)
target_include_directories(vkray_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vkray_bench PRIVATE vkray_lib embree)
# the shared folder (scenes/external/) sits beside the repository
target_compile_definitions(vkray_bench PRIVATE VKRAY_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
                                               VKRAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               VKRAY_EXECUTABLE="$<TARGET_FILE:vkray>")
add_dependencies(vkray_bench vkray) # first-sample runs the executable
vkray_warnings(vkray_bench)
