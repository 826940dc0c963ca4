add_library(bidacl_test_main STATIC test_main.cpp golden.cpp)
target_link_libraries(bidacl_test_main PUBLIC bidacl_core doctest::doctest)
target_compile_definitions(bidacl_test_main PUBLIC
  BIDACL_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  BIDACL_SHARED="${CMAKE_SOURCE_DIR}/../shared")

# One executable per tests/test_*.cpp, registered with CTest under its name.
file(GLOB BIDACL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
list(REMOVE_ITEM BIDACL_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/test_main.cpp)
foreach(src ${BIDACL_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE bidacl_test_main)
  # Some tests run the bidacl tool itself.
  add_dependencies(${name} bidacl)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endforeach()

# The checkpoint reader's libFuzzer target, built with clang whatever compiles the rest
# (libFuzzer is clang's). Off by default; -DBIDACL_FUZZ=ON builds it and registers a
# bounded CTest run (BIDACL_FUZZ_SECONDS) seeded with the checkpoint fixtures.
option(BIDACL_FUZZ "build the checkpoint reader's libFuzzer target (needs clang with libFuzzer)" OFF)
set(BIDACL_FUZZ_SECONDS 30 CACHE STRING "how long the fuzz_checkpoint test fuzzes")
if(BIDACL_FUZZ)
  find_program(BIDACL_CLANGXX NAMES clang++ clang++-15 clang++-14)
  set(fuzz_flags -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  if(BIDACL_CLANGXX)
    execute_process(COMMAND ${BIDACL_CLANGXX} ${fuzz_flags} -x c++ -o /dev/null -
                    INPUT_FILE ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/probe.cpp RESULT_VARIABLE fuzz_probe OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(NOT BIDACL_CLANGXX OR NOT fuzz_probe EQUAL 0)
    message(WARNING "BIDACL_FUZZ: no clang++ with libFuzzer found (apt-get install clang libclang-rt-14-dev); "
                    "fuzz_checkpoint is not built")
  else()
    set(reader bytes dtype stored_tensor zip_archive pickle torch_zip json safetensors state_dict)
    list(TRANSFORM reader PREPEND ${CMAKE_SOURCE_DIR}/net/checkpoint/)
    list(TRANSFORM reader APPEND .cpp)
    file(GLOB reader_headers ${CMAKE_SOURCE_DIR}/net/checkpoint/*.h)
    set(fuzz_bin ${CMAKE_CURRENT_BINARY_DIR}/fuzz_checkpoint)
    add_custom_command(OUTPUT ${fuzz_bin}
      COMMAND ${BIDACL_CLANGXX} ${fuzz_flags} -I${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_checkpoint.cpp
              ${reader} -lz -o ${fuzz_bin}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_checkpoint.cpp ${reader} ${reader_headers}
      COMMENT "Building fuzz_checkpoint with clang libFuzzer" VERBATIM)
    add_custom_target(fuzz_checkpoint ALL DEPENDS ${fuzz_bin})
    # Seeds: the fixtures as files, and their pickles alone (inputs starting with PROTO).
    set(seeds ${CMAKE_CURRENT_BINARY_DIR}/fuzz_seeds)
    file(GLOB fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/checkpoint/*)
    file(COPY ${fixtures} DESTINATION ${seeds})
    foreach(ckpt nested protocol4 bare)
      file(ARCHIVE_EXTRACT INPUT ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/checkpoint/${ckpt}.pth
           DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/fuzz_unzipped PATTERNS ${ckpt}/data.pkl)
      file(COPY_FILE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_unzipped/${ckpt}/data.pkl ${seeds}/${ckpt}.pkl)
    endforeach()
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus)
    add_test(NAME fuzz_checkpoint
             COMMAND ${fuzz_bin} -max_total_time=${BIDACL_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                     -print_final_stats=1 ${CMAKE_CURRENT_BINARY_DIR}/fuzz_corpus ${seeds})
    set_tests_properties(fuzz_checkpoint PROPERTIES TIMEOUT 900)
  endif()
endif()

# Oclgrind, a second OpenCL implementation: a simulated GPU-typed device, so every op takes
# its GPU plan, that checks every memory access (tests/oclgrind/selftest.sh fails on a
# mismatch and on any error Oclgrind reports). It interprets every work-item, hence the
# small size class. Data-race detection costs several times more: it runs over the ops
# whose kernels use local memory or barriers (add an op here when its kernel does).
# Oclgrind 21.10's --uninitialized aborts on LLVM's `freeze` (most kernels that divide by
# a variable), reports min/max over int8 halves of defined values (hmin16 in
# kernels/common.cl) and crashes after a few kernels, so it runs over the ops it handles.
find_program(BIDACL_OCLGRIND oclgrind)
if(BIDACL_OCLGRIND)
  set(oclgrind_selftest ${CMAKE_CURRENT_SOURCE_DIR}/oclgrind/selftest.sh $<TARGET_FILE:bidacl>)
  set(BIDACL_LOCAL_MEMORY_OPS instanceNorm batchNormBatchStats)
  set(BIDACL_UNINITIALIZED_OPS axpby mul gruCombine affine contextUpsample)
  list(TRANSFORM BIDACL_LOCAL_MEMORY_OPS PREPEND "--op;" OUTPUT_VARIABLE local_memory_ops)
  list(TRANSFORM BIDACL_UNINITIALIZED_OPS PREPEND "--op;" OUTPUT_VARIABLE uninitialized_ops)
  add_test(NAME oclgrind_selftest COMMAND ${oclgrind_selftest} --check-api -- --size small)
  add_test(NAME oclgrind_data_races COMMAND ${oclgrind_selftest} --data-races -- --size small ${local_memory_ops})
  add_test(NAME oclgrind_uninitialized COMMAND ${oclgrind_selftest} --uninitialized -- --size small ${uninitialized_ops})
  # Under oclgrind the simulator is the only device: the default refuses it, its name selects it.
  add_test(NAME oclgrind_device_choice COMMAND ${BIDACL_OCLGRIND} $<TARGET_FILE:test_device_selection>)
  set_tests_properties(oclgrind_selftest oclgrind_data_races oclgrind_uninitialized oclgrind_device_choice
                       PROPERTIES TIMEOUT 900)
else()
  message(WARNING "oclgrind not found (apt-get install oclgrind, or run tools/setup): the Oclgrind tests are not registered")
endif()

# The engine alone (BIDACL_VIDEO=OFF) configures and builds where OpenCV, Eigen, CLBlast
# and doctest cannot be found, and its selftest runs.
add_test(NAME engine_only_build
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/engine_only
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -P ${CMAKE_CURRENT_SOURCE_DIR}/engine_only_build.cmake)
set_tests_properties(engine_only_build PROPERTIES TIMEOUT 1800)
