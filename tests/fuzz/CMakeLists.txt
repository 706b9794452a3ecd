# Fuzz targets of the importers (README.md). Two ways to build them:
#  - VKRAY_FUZZ=ON with clang (the build-fuzz folder of `make test`):
#    libFuzzer targets, the importers compiled with ASan and UBSan; the CTest
#    test fuzz.NAME (label "fuzz") fuzzes for VKRAY_FUZZ_SECONDS from the
#    seeds and fails on a crash, a leak, a hang (-timeout), a sanitizer report
#    or an exception other than InputError;
#  - otherwise (the ordinary build, any compiler): fuzz_replay_NAME runs the
#    target once on each seed (replay_main.cpp), test fuzz_replay.NAME (label
#    "unit").
# A target is one source file and one vkray_add_fuzzer() line:
#   vkray_add_fuzzer(NAME SOURCE FILE.cpp SEEDS DIR_OR_FILE...)
option(VKRAY_FUZZ "Build the importers' libFuzzer targets (clang: -fsanitize=fuzzer,address,undefined)" OFF)
set(VKRAY_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs in ctest (-max_total_time)")
# A fixed seed makes `make test` explore the same inputs on every run (a CI
# failure can be reproduced); 0 lets libFuzzer pick one for wider searches.
set(VKRAY_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed (0: random)")

if(VKRAY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VKRAY_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++); this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # the importers (host/core, scene, io) once more, instrumented; linked with
  # what vkray_lib links but the embedded shaders
  get_target_property(vkray_sources vkray_lib SOURCES)
  list(FILTER vkray_sources INCLUDE REGEX "host/(core|scene|io)/")
  get_target_property(vkray_libraries vkray_lib LINK_LIBRARIES)
  list(REMOVE_ITEM vkray_libraries vkray_shaders)
  set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_library(vkray_fuzz_io STATIC ${vkray_sources})
  target_include_directories(vkray_fuzz_io PUBLIC ${CMAKE_SOURCE_DIR}/host ${CMAKE_SOURCE_DIR}/shaders)
  target_compile_definitions(vkray_fuzz_io PUBLIC VKRAY_VERSION="${PROJECT_VERSION}" GLM_FORCE_XYZW_ONLY
                                                 VKRAY_IMAGE_MODULE_DIR="${CMAKE_BINARY_DIR}")
  target_compile_options(vkray_fuzz_io PUBLIC ${sanitizers} -fsanitize=fuzzer-no-link)
  target_link_libraries(vkray_fuzz_io PUBLIC ${vkray_libraries})
  add_custom_target(vkray_fuzzers)
  add_dependencies(vkray_fuzzers vkray_oiio) # read_image's module (core/image_codec.h)
endif()

function(vkray_add_fuzzer name)
  cmake_parse_arguments(PARSE_ARGV 1 FUZZ "" "SOURCE" "SEEDS")
  if(VKRAY_FUZZ)
    set(target fuzz_${name})
    # libFuzzer reads seed folders as corpora and seed files through -seed_inputs
    set(seed_dirs "")
    set(seed_files "")
    foreach(seed IN LISTS FUZZ_SEEDS)
      if(IS_DIRECTORY ${seed})
        list(APPEND seed_dirs ${seed})
      else()
        list(APPEND seed_files ${seed})
      endif()
    endforeach()
    set(seed_option "")
    if(seed_files)
      list(JOIN seed_files "," seed_files)
      set(seed_option -seed_inputs=${seed_files})
    endif()
    add_executable(fuzz_${name} ${FUZZ_SOURCE})
    target_link_libraries(fuzz_${name} PRIVATE vkray_fuzz_io)
    target_link_options(fuzz_${name} PRIVATE ${sanitizers} -fsanitize=fuzzer)
    add_dependencies(vkray_fuzzers fuzz_${name})
    # new inputs go to a corpus folder of the build; the seeds are only read
    set(corpus ${CMAKE_BINARY_DIR}/fuzz-corpus/${name})
    add_test(NAME fuzz.${name}
             COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1:quarantine_size_mb=64
                     LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp
                     UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
                     $<TARGET_FILE:fuzz_${name}> -max_total_time=${VKRAY_FUZZ_SECONDS} -timeout=10 -seed=${VKRAY_FUZZ_SEED}
                     -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1
                     -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz-artifacts/${name}-
                     ${seed_option} ${corpus} ${seed_dirs})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz
                         TIMEOUT 600 FIXTURES_REQUIRED fuzz_corpus_${name})
    add_test(NAME fuzz.${name}.corpus
             COMMAND ${CMAKE_COMMAND} -E make_directory ${corpus} ${CMAKE_BINARY_DIR}/fuzz-artifacts)
    set_tests_properties(fuzz.${name}.corpus PROPERTIES LABELS fuzz FIXTURES_SETUP fuzz_corpus_${name})
  else()
    set(target fuzz_replay_${name})
    add_executable(fuzz_replay_${name} ${FUZZ_SOURCE} replay_main.cpp)
    target_link_libraries(fuzz_replay_${name} PRIVATE vkray_lib)
    vkray_warnings(fuzz_replay_${name})
    add_test(NAME fuzz_replay.${name} COMMAND fuzz_replay_${name} ${FUZZ_SEEDS})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS unit)
  endif()
  target_compile_definitions(${target} PRIVATE VKRAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endfunction()

set(scenes ${CMAKE_SOURCE_DIR}/scenes)
set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
# every shipped scene, good and bad (scenes/ holds schema.json too: not a scene, a fine input)
vkray_add_fuzzer(json_scene SOURCE fuzz_json_scene.cpp
                 SEEDS ${scenes}/bad ${scenes}/features ${scenes}/parity
                       ${scenes}/cornell-box.json ${scenes}/instances.json ${scenes}/meshes.json
                       ${scenes}/primitives.json ${scenes}/spheres.json ${scenes}/schema.json
                       ${corpus}/json)
vkray_add_fuzzer(ply SOURCE fuzz_ply.cpp SEEDS ${corpus}/ply ${scenes}/meshes/blob.ply)
vkray_add_fuzzer(obj SOURCE fuzz_obj.cpp SEEDS ${corpus}/obj)
vkray_add_fuzzer(gltf SOURCE fuzz_gltf.cpp SEEDS ${corpus}/gltf ${scenes}/gltf/materials.gltf)
vkray_add_fuzzer(lua SOURCE fuzz_lua.cpp SEEDS ${CMAKE_SOURCE_DIR}/tests/io/lua ${scenes}/lua ${corpus}/lua)
vkray_add_fuzzer(image SOURCE fuzz_image.cpp SEEDS ${corpus}/image ${scenes}/textures)
vkray_add_fuzzer(xml SOURCE fuzz_xml.cpp SEEDS ${CMAKE_SOURCE_DIR}/tests/io/ceng795/features-2019.xml
                 ${CMAKE_SOURCE_DIR}/tests/io/ceng795/features-2021.xml)
