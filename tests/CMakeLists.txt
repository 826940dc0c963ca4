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
  if(BIDACL_SANITIZE)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${BIDACL_SANITIZE_ENV}")
  endif()
endforeach()

# libFuzzer targets of the readers (off by default: -DBIDACL_FUZZ=ON).
add_subdirectory(fuzz)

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
  set(BIDACL_LOCAL_MEMORY_OPS instanceNorm batchNormBatchStats Conv2dTiled)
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
  if(BIDACL_SANITIZE)
    set_tests_properties(oclgrind_selftest oclgrind_data_races oclgrind_uninitialized oclgrind_device_choice
                         PROPERTIES ENVIRONMENT "${BIDACL_SANITIZE_ENV}")
  endif()
else()
  # The suite must not pass by leaving the second implementation out.
  message(FATAL_ERROR "oclgrind not found: the tests run every kernel on it (tools/setup --test installs it)")
endif()

# The engine alone (BIDACL_VIDEO=OFF) configures and builds where OpenCV, Eigen, CLBlast
# and doctest cannot be found, and its selftest runs.
add_test(NAME engine_only_build
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/engine_only
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -P ${CMAKE_CURRENT_SOURCE_DIR}/engine_only_build.cmake)
set_tests_properties(engine_only_build PROPERTIES TIMEOUT 1800)
