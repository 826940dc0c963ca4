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
