file(GLOB BIDACL_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
if(NOT BIDACL_VIDEO)  # these use the video layer
  list(FILTER BIDACL_BENCHES EXCLUDE REGEX "/bench_(metrics|pipeline|synth)\\.cpp$")
endif()
foreach(src ${BIDACL_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE bidacl_core)
  target_compile_definitions(${name} PRIVATE BIDACL_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()

# bench/compare_official's table and picture from a small timings JSON (no release, no PyTorch).
# The top level enables testing after adding this directory, hence the call here.
if(BIDACL_VIDEO)
  enable_testing()
  add_test(NAME compare_official_report COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/compare_official_test.py)
  set_tests_properties(compare_official_report PROPERTIES TIMEOUT 120)
endif()
