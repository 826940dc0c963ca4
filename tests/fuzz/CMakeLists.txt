# The readers' libFuzzer targets, built with clang whatever compiles the rest (libFuzzer
# is clang's). Off by default; -DBIDACL_FUZZ=ON builds them and registers a bounded CTest
# run of each (BIDACL_FUZZ_SECONDS) from its seeds and the crash-free corpus kept in the
# repository (tests/fuzz/seeds/<reader>, tests/fuzz/corpus/<reader>); new inputs go to
# the build directory. The reader sources are compiled with coverage and sanitizers; the
# few runtime helpers they call (shapes, errors) link from bidacl_core.
option(BIDACL_FUZZ "build the readers' libFuzzer targets (needs clang with libFuzzer)" OFF)
set(BIDACL_FUZZ_SECONDS 30 CACHE STRING "how long each fuzz_* test fuzzes")
if(NOT BIDACL_FUZZ)
  return()
endif()
find_program(BIDACL_CLANGXX NAMES clang++ clang++-15 clang++-14)
set(fuzz_flags -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
               -DCL_HPP_TARGET_OPENCL_VERSION=120 -DCL_HPP_MINIMUM_OPENCL_VERSION=120 -DCL_TARGET_OPENCL_VERSION=120)
if(BIDACL_CLANGXX)
  execute_process(COMMAND ${BIDACL_CLANGXX} ${fuzz_flags} -x c++ -o /dev/null -
                  INPUT_FILE ${CMAKE_CURRENT_SOURCE_DIR}/probe.cpp RESULT_VARIABLE fuzz_probe OUTPUT_QUIET ERROR_QUIET)
endif()
if(NOT BIDACL_CLANGXX OR NOT fuzz_probe EQUAL 0)
  message(WARNING "BIDACL_FUZZ: no clang++ with libFuzzer found (apt-get install clang libclang-rt-14-dev); "
                  "the fuzz targets are not built")
  return()
endif()

# bidacl_fuzz(NAME SOURCES <repo-relative .cpp> LIBS <link flags> SEEDS <dirs>)
function(bidacl_fuzz name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS;SEEDS" ${ARGN})
  list(TRANSFORM F_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/)
  set(bin ${CMAKE_CURRENT_BINARY_DIR}/fuzz_${name})
  file(GLOB_RECURSE headers ${CMAKE_SOURCE_DIR}/video/io/*.h ${CMAKE_SOURCE_DIR}/video/datasets/*.h
       ${CMAKE_SOURCE_DIR}/net/checkpoint/*.h)
  list(TRANSFORM OpenCV_INCLUDE_DIRS PREPEND -isystem OUTPUT_VARIABLE opencv_includes)
  add_custom_command(OUTPUT ${bin}
    COMMAND ${BIDACL_CLANGXX} ${fuzz_flags} -I${CMAKE_SOURCE_DIR} ${opencv_includes} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp
            ${F_SOURCES} $<TARGET_FILE:bidacl_core> ${F_LIBS} -o ${bin}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp ${F_SOURCES} ${headers} bidacl_core
    COMMENT "Building fuzz_${name} with clang libFuzzer" VERBATIM)
  add_custom_target(fuzz_${name} ALL DEPENDS ${bin})
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
  file(MAKE_DIRECTORY ${corpus})
  add_test(NAME fuzz_${name}
           COMMAND ${bin} -max_total_time=${BIDACL_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                   ${corpus} ${F_SEEDS})
  set_tests_properties(fuzz_${name} PROPERTIES TIMEOUT 900)
endfunction()

# The checkpoint reader. An input starting like a pickle goes straight to the unpickler,
# so its seeds are the fixtures as files and their pickles alone.
set(ckpt_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds_checkpoint)
file(GLOB fixtures ${CMAKE_SOURCE_DIR}/tests/fixtures/checkpoint/*)
file(COPY ${fixtures} DESTINATION ${ckpt_seeds})
foreach(ckpt nested protocol4 bare)
  file(ARCHIVE_EXTRACT INPUT ${CMAKE_SOURCE_DIR}/tests/fixtures/checkpoint/${ckpt}.pth
       DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/unzipped PATTERNS ${ckpt}/data.pkl)
  file(COPY_FILE ${CMAKE_CURRENT_BINARY_DIR}/unzipped/${ckpt}/data.pkl ${ckpt_seeds}/${ckpt}.pkl)
endforeach()
set(checkpoint_reader bytes dtype stored_tensor zip_archive pickle torch_zip json safetensors state_dict)
list(TRANSFORM checkpoint_reader PREPEND net/checkpoint/)
list(TRANSFORM checkpoint_reader APPEND .cpp)
bidacl_fuzz(checkpoint SOURCES ${checkpoint_reader} LIBS -lz SEEDS ${ckpt_seeds})

# The readers of disparity, flow, arrays and annotations, each with its seeds and corpus.
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(opencl $<TARGET_FILE:OpenCL::OpenCL>)
bidacl_fuzz(pfm SOURCES video/io/pfm.cpp video/io/atomic_file.cpp net/checkpoint/bytes.cpp LIBS ${opencl}
            SEEDS ${here}/seeds/pfm ${here}/corpus/pfm)
bidacl_fuzz(flo SOURCES video/io/flo.cpp video/io/atomic_file.cpp net/checkpoint/bytes.cpp LIBS ${opencl}
            SEEDS ${here}/seeds/flo ${here}/corpus/flo)
bidacl_fuzz(npy SOURCES video/io/npy.cpp LIBS ${opencl} SEEDS ${here}/seeds/npy ${here}/corpus/npy)
bidacl_fuzz(png16 SOURCES video/io/image.cpp video/io/atomic_file.cpp net/checkpoint/bytes.cpp
            LIBS $<TARGET_FILE:opencv_imgcodecs> $<TARGET_FILE:opencv_imgproc> $<TARGET_FILE:opencv_core> ${opencl}
            SEEDS ${here}/seeds/png16 ${here}/corpus/png16)
bidacl_fuzz(dynamic_replica SOURCES video/datasets/dynamic_replica_annotations.cpp net/checkpoint/json.cpp
            video/io/gzip.cpp net/checkpoint/bytes.cpp LIBS -lz ${opencl}
            SEEDS ${here}/seeds/dynamic_replica ${here}/corpus/dynamic_replica)
