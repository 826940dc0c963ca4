# Configures SOURCE into BINARY with BIDACL_VIDEO=OFF and every package beyond OpenCL, zlib
# and the header-only nlohmann-json and CLI11 hidden from find_package, builds the engine's targets (the tool and the network
# benchmark) and runs one selftest op on them. LAUNCHER: the compiler launcher (ccache)
# of the calling build, if any.
foreach(pkg OpenCV Eigen3 CLBlast doctest Python3 pybind11)
  list(APPEND hide -DCMAKE_DISABLE_FIND_PACKAGE_${pkg}=ON)
endforeach()
if(LAUNCHER)
  list(APPEND hide -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --no-warn-unused-cli -S ${SOURCE} -B ${BINARY} -DCMAKE_BUILD_TYPE=Release -DBIDACL_VIDEO=OFF ${hide})
run(${CMAKE_COMMAND} --build ${BINARY} -j2 --target bidacl bench_networks)
run(${BINARY}/bidacl selftest --op warpLocalCorrelation --size small)
