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
