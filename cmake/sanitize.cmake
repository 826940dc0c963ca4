# -DBIDACL_SANITIZE=ON: everything (library, tool, tests, benches) with AddressSanitizer
# and UndefinedBehaviorSanitizer; undefined behaviour aborts (no recovery), so a report
# fails its test. Build it in a separate directory: it is slow and its binaries larger.
# Leak reports from the OpenCL driver's own allocations are suppressed (sanitize.supp);
# the tests set ASAN_OPTIONS/LSAN_OPTIONS/UBSAN_OPTIONS themselves (tests/CMakeLists.txt).
# use_tls=0: PoCL dlopens a library per compiled kernel, and once glibc has grown its
# dynamic-TLS vector LeakSanitizer (GCC 12's) reads a stale entry of it and crashes at
# exit ("Tracer caught signal 11" after "DTLS 35 at 0x...24c7"). Without thread-local
# storage as roots LeakSanitizer can only report more, never less: what a library keeps
# only there is suppressed by name in sanitize.supp.
option(BIDACL_SANITIZE "build with ASan + UBSan" OFF)
if(BIDACL_SANITIZE)
  set(BIDACL_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${BIDACL_SANITIZE_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  # verify_asan_link_order=0: under Oclgrind (which preloads its OpenCL runtime) and in
  # Python (which preloads BIDACL_ASAN_PRELOAD) ASan's runtime is not first. A host not
  # built with ASan preloads libstdc++ too, or ASan finds no __cxa_throw to intercept.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE asan_runtime
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so OUTPUT_VARIABLE cxx_runtime
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(BIDACL_ASAN_PRELOAD "${asan_runtime} ${cxx_runtime}")
  set(BIDACL_SANITIZE_ENV
      "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1:verify_asan_link_order=0"
      "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/cmake/sanitize.supp:print_suppressions=0:use_tls=0"
      "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
