# fuzz/ — libFuzzer harnesses (clang only), built by fuzz/run.sh into build-fuzz/ with SUNSIM_FUZZ=ON: the whole
# library is then compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SUNSIM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
foreach(target config igrf)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE adcs)
  target_compile_options(fuzz_${target} PRIVATE ${SUNSIM_WARNINGS})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
