# Five GoogleTest binaries discovered by CTest:
#   vkray_unit_tests      (label "unit")       everything that needs no Vulkan device
#   vkray_cli_tests       (label "cli")        tests/cli/: the switch audit, the vkray binary on
#                                              the CPU device (docs/switch-audit.md)
#   vkray_gpu_tests       (label "gpu")        tests/gpu/ and tests/parity/: lavapipe, validation layer on
#   vkray_hostile_tests   (label "hostile")    tests/hostile/: the vkray binary on crafted inputs, each
#                                              in a child under an address-space limit and a timeout
#   vkray_jobs_tests      (label "jobs")       tests/jobs/: rendering as a job (batches, signals,
#                                              checkpoints, resume, regions, sample ranges, merge)
#   vkray_reference_tests (label "reference")  tests/reference/*_test.cpp, slow comparisons against
#                                              converged renders (the denoiser's quality),
#   vkray_window_tests    (label "window")     tests/window/: `vkray view` under an Xvfb of its own,
# and a Python driver, tests/reference/ (label "reference"): vkray against Mitsuba 3.
include(GoogleTest)

file(GLOB_RECURSE ALL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(GPU_TESTS ${ALL_TESTS})
list(FILTER GPU_TESTS INCLUDE REGEX "/tests/(gpu|parity)/")
set(UNIT_TESTS ${ALL_TESTS})
list(FILTER UNIT_TESTS EXCLUDE REGEX "/tests/(gpu|parity|hostile|reference|window|jobs|cli)/")
set(JOBS_TESTS ${ALL_TESTS})
list(FILTER JOBS_TESTS INCLUDE REGEX "/tests/jobs/")
set(CLI_TESTS ${ALL_TESTS})
list(FILTER CLI_TESTS INCLUDE REGEX "/tests/cli/")
set(HOSTILE_TESTS ${ALL_TESTS})
list(FILTER HOSTILE_TESTS INCLUDE REGEX "/tests/hostile/")
set(REFERENCE_TESTS ${ALL_TESTS})
list(FILTER REFERENCE_TESTS INCLUDE REGEX "/tests/reference/")
set(WINDOW_TESTS ${ALL_TESTS})
list(FILTER WINDOW_TESTS INCLUDE REGEX "/tests/window/")

set(TEST_ENV
  "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache"
  "VKRAY_KERNEL_CACHE_DIR=${CMAKE_BINARY_DIR}/kernel-cache"
  "VKRAY_TEST_OUTPUT=${CMAKE_BINARY_DIR}/test-output")

function(vkray_test_binary name label)
  add_executable(${name} ${ARGN})
  # OpenImageIO: tests write and check image files directly; vkray loads it as a module
  target_link_libraries(${name} PRIVATE vkray_lib OpenImageIO::OpenImageIO GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VKRAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    VKRAY_EXECUTABLE="$<TARGET_FILE:vkray>"
    RNG_TEST_GROUP_SIZE=${VKRAY_RNG_TEST_GROUP_SIZE})
  add_dependencies(${name} vkray)
  vkray_warnings(${name})
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS ${label} ENVIRONMENT "${TEST_ENV}")
endfunction()

# (tests/bench/: the benchmark's wide BVH builder, bench/wide_bvh.cpp, which needs no Embree)
vkray_test_binary(vkray_unit_tests unit ${UNIT_TESTS} ${CMAKE_SOURCE_DIR}/bench/wide_bvh.cpp)
vkray_test_binary(vkray_gpu_tests gpu ${GPU_TESTS} parity/image_compare.cpp gpu/render_util.cpp)
vkray_test_binary(vkray_hostile_tests hostile ${HOSTILE_TESTS})
vkray_test_binary(vkray_cli_tests cli ${CLI_TESTS})
vkray_test_binary(vkray_reference_tests reference ${REFERENCE_TESTS})
vkray_test_binary(vkray_window_tests window ${WINDOW_TESTS} parity/image_compare.cpp)
vkray_test_binary(vkray_jobs_tests jobs ${JOBS_TESTS})

# The JSON Schema agrees with the loader on the shipped scenes (Debian's
# python3 with python3-jsonschema, installed by scripts/install-deps.sh --test).
add_test(NAME SceneSchema.ShippedScenesValidate
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_schema.py ${CMAKE_SOURCE_DIR})
set_tests_properties(SceneSchema.ShippedScenesValidate PROPERTIES LABELS unit)

# Every shared struct names each field and static_asserts its layout; no
# source reads a packed component of one (issue 12).
add_test(NAME Layout.NamedFieldsOnly
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_layout_access.py ${CMAKE_SOURCE_DIR})
set_tests_properties(Layout.NamedFieldsOnly PROPERTIES LABELS unit)

# Imports run only downward (DESIGN.md): app -> gpu, cpu -> render, bvh, io
# -> scene -> core -> shaders/shared; fails naming each include that runs up.
add_test(NAME Layers.IncludesRunDownward
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_includes.py ${CMAKE_SOURCE_DIR})
set_tests_properties(Layers.IncludesRunDownward PROPERTIES LABELS unit)

# Each GLSL module and its C++ twin define the same functions in the same
# order with the same parameters (issue 12); fails naming each difference.
add_test(NAME Twins.ReadAlike
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/scripts/check_twins.py ${CMAKE_SOURCE_DIR})
set_tests_properties(Twins.ReadAlike PROPERTIES LABELS unit)

# The Blender exporter against Blender's own render (label "blender"): needs
# Blender's Python module in the python3 on PATH (`pip install bpy`, which
# scripts/install-deps.sh --test tries); without it the test prints why and is skipped.
find_program(VKRAY_PYTHON3 python3 REQUIRED)
add_test(NAME Blender.ExportMatchesBlenderMask
         COMMAND ${VKRAY_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/blender/blender_mask_test.py
                 $<TARGET_FILE:vkray> ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/test-output/blender)
set_tests_properties(Blender.ExportMatchesBlenderMask PROPERTIES
  LABELS blender SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT "${TEST_ENV}")

# The Ray farm driver (tools/vkray_farm): a local Ray renders the Cornell box as
# regions x sample ranges, a worker killed mid-task; the merges are exact.
# Skipped, with the reason printed, without Ray (scripts/install-deps.sh --test
# installs it into a virtual environment of its own, which the test finds).
add_test(NAME Farm.RayRendersRegionsAndSampleRangesExactly
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/farm/farm_test.py
                 --vkray $<TARGET_FILE:vkray> --source-dir ${CMAKE_SOURCE_DIR})
set_tests_properties(Farm.RayRendersRegionsAndSampleRangesExactly PROPERTIES
  LABELS farm SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT "${TEST_ENV}")
# ... and a 4-frame animation as 2x2 regions x 4 frames, equal to --frames in one process.
add_test(NAME Farm.RayRendersAnimationFramesExactly
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/farm/farm_test.py
                 --vkray $<TARGET_FILE:vkray> --source-dir ${CMAKE_SOURCE_DIR} --part animation)
set_tests_properties(Farm.RayRendersAnimationFramesExactly PROPERTIES
  LABELS farm SKIP_RETURN_CODE 77 TIMEOUT 600 ENVIRONMENT "${TEST_ENV}")

# vkray's Cornell box on lavapipe against Mitsuba 3's mi.cornell_box(), by the
# statistical rule of DESIGN.md; also checks that a 5% brighter light is
# rejected. Skipped, with the reason printed, when Mitsuba 3 is not installed
# (scripts/install-deps.sh --test installs it into a virtual environment of its own,
# which the driver finds by itself).
add_test(NAME Reference.MitsubaCornellBox
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reference/mitsuba_cornell_test.py
                 --vkray $<TARGET_FILE:vkray>
                 --out-dir ${CMAKE_BINARY_DIR}/test-output/reference)
set_tests_properties(Reference.MitsubaCornellBox PROPERTIES
  LABELS reference SKIP_RETURN_CODE 77 TIMEOUT 1200 ENVIRONMENT "${TEST_ENV}")

# The importers' fuzz targets (tests/fuzz/README.md): seed replays here, libFuzzer with VKRAY_FUZZ=ON.
add_subdirectory(fuzz)
