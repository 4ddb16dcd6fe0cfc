cmake_minimum_required(VERSION 3.25)
project(sunsim VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the simulation is meant to be fast.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SUNSIM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(SUNSIM_BUILD_BENCH "Build the benchmarks" ON)
# The Python package's extension (python/, built by `pip install .` through pyproject.toml; needs nanobind).
option(SUNSIM_PYTHON "Build the Python extension sunsim._core (nanobind)" OFF)
if(SUNSIM_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # libadcs.a is linked into a shared module
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# ERFA (liberfa-dev): the IAU SOFA routines behind the high-accuracy Sun (src/sun_erfa.cpp only).
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(ERFA REQUIRED)

set(SUNSIM_WARNINGS -Wall -Wextra -Wpedantic)

# Sanitizers (./test.sh builds build-asan/ with SUNSIM_SANITIZE=ON) and the libFuzzer harnesses (fuzz/run.sh
# builds build-fuzz/ with clang and SUNSIM_FUZZ=ON, which implies the sanitizers). Everything is instrumented.
option(SUNSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SUNSIM_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)
if(SUNSIM_SANITIZE OR SUNSIM_FUZZ)
  set(SUNSIM_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${SUNSIM_SANITIZER_FLAGS})
  add_link_options(${SUNSIM_SANITIZER_FLAGS})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 warns "may be used uninitialized" inside <regex> and <functional> once ASan instruments them (false
    # positives its manual warns of); the normal build keeps the warning.
    list(APPEND SUNSIM_WARNINGS -Wno-maybe-uninitialized)
  endif()
endif()
if(SUNSIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# --- library -----------------------------------------------------------------
option(SUNSIM_PCH "Precompile the heavy third-party headers (faster builds; no effect on the code)" ON)
# Unity builds (build time only), in the sanitized build (SUNSIM_SANITIZE, ./test.sh's second pass): the
# library's, the CLI's and the tests' sources compiled in batches of 8 files (in name order), so that the
# templates they share (nlohmann::json, CLI11, Catch2's macros, Eigen) are instantiated and optimised once a
# batch instead of once a file (./test.sh's sanitized build from a fresh clone: 531 s -> 327 s). The normal build
# compiles each file alone, so that each stays self-contained and the shipped library's inlining is that of one
# file at a time; the files with their own compile options are always compiled alone (CMake leaves them out of
# the batches). A batch is one translation unit: two files' anonymous-namespace helpers of the same name in one
# batch are a compile error there (a redefinition or an ambiguous call), so such names are shared (tests/*_util.hpp)
# or renamed; some still repeat in files that the batches keep apart today (a test file added or removed may
# bring two together: rename one). The fuzzing build's -O0 gained nothing from it.
option(SUNSIM_UNITY "Compile the sources in unity batches in the sanitized build (faster cold builds)" ON)
set(SUNSIM_UNITY_BATCH 8)
file(GLOB ADCS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/src/config/*.cpp
  ${PROJECT_SOURCE_DIR}/src/modes/*.cpp ${PROJECT_SOURCE_DIR}/src/campaign/*.cpp ${PROJECT_SOURCE_DIR}/src/lanes/*.cpp)
# A Python build may link a normal build's library instead of compiling it again (./test.sh does: the cold suite
# compiled the library once more for the package): SUNSIM_PREBUILT_ADCS, the libadcs.a of a build of these
# sources (position-independent, below).
set(SUNSIM_PREBUILT_ADCS "" CACHE FILEPATH "Python builds: link this libadcs.a of a normal build of the same sources")
# What the library links (the built one privately, an imported one through its interface).
set(ADCS_LINKED_LIBS SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
    SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunnonlinsolfixedpoint_shared
    ERFA::erfa)
if(SUNSIM_PREBUILT_ADCS)
  if(NOT SUNSIM_PYTHON OR NOT EXISTS "${SUNSIM_PREBUILT_ADCS}")
    message(FATAL_ERROR "SUNSIM_PREBUILT_ADCS=${SUNSIM_PREBUILT_ADCS}: only with SUNSIM_PYTHON=ON, and the file must exist")
  endif()
  add_library(adcs STATIC IMPORTED GLOBAL)
  set_target_properties(adcs PROPERTIES IMPORTED_LOCATION "${SUNSIM_PREBUILT_ADCS}")
  target_include_directories(adcs INTERFACE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(adcs INTERFACE Eigen3::Eigen Threads::Threads ${ADCS_LINKED_LIBS})
else()
  add_library(adcs ${ADCS_SOURCES})
  target_include_directories(adcs PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_include_directories(adcs PRIVATE ${PROJECT_SOURCE_DIR}/src)  # src/config/*.hpp: private headers
  target_link_libraries(adcs
    PUBLIC Eigen3::Eigen Threads::Threads
    PRIVATE ${ADCS_LINKED_LIBS}
            $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)  # header-only: not needed by an installed consumer
  target_compile_options(adcs PRIVATE ${SUNSIM_WARNINGS})
  if(SUNSIM_UNITY AND SUNSIM_SANITIZE)
    set_target_properties(adcs PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${SUNSIM_UNITY_BATCH})
  endif()
  # The batched IGRF (src/igrf.cpp) is bit-identical to the point-by-point one only if no multiply-add is fused:
  # said explicitly for this file, whatever the compiler's default (GCC's in GNU mode, Clang's: contraction on).
  # -fno-math-errno lets a kernel take the square roots of its lanes in one instruction (the same correctly
  # rounded results; only errno, which nothing reads, is not set for a negative argument).
  # The files compiled with -ffp-contract=off besides igrf.cpp (why each: below).
  set(SUNSIM_NO_CONTRACT_SOURCES)
  foreach(f plant_lanes dynamics integrator disturbances gyrostat_general sun sgp4 orbit geodesy)
    list(APPEND SUNSIM_NO_CONTRACT_SOURCES ${PROJECT_SOURCE_DIR}/src/${f}.cpp)
  endforeach()
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set_source_files_properties(${PROJECT_SOURCE_DIR}/src/igrf.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
    # and the plant's period in SIMD lanes (plant_lanes.cpp, lanes/avx.cpp) is bit-identical to the scalar
    # right-hand side and RK4 (dynamics.cpp, integrator.cpp) only if none fuses one (with an FMA target,
    # -march=native)
    # (disturbances.cpp: the disturbance torques' scalar statement in the plant's right-hand side, which must
    # give their Eigen statement's bits; gyrostat_general.cpp: the general right-hand side's, likewise; sun.cpp
    # and sgp4.cpp: the sines by table and turn, src/small_rotation.hpp, the same bits wherever they are inlined;
    # the SIMD lanes of sgp4.cpp, orbit.cpp and geodesy.cpp, compiled for AVX2 (+ FMA) and AVX-512F, the scalar
    # code's roundings)
    set_source_files_properties(${SUNSIM_NO_CONTRACT_SOURCES} PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
    # (sgp4.cpp: also -fno-math-errno, as igrf.cpp, for its lanes' square roots in one instruction)
    set_source_files_properties(${PROJECT_SOURCE_DIR}/src/sgp4.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
  endif()
  # lanes/avx.cpp alone is compiled for AVX (4 lanes in a 256-bit register; no FMA: the scalar code's roundings),
  # and called only where the CPU has it (plant_lanes.cpp asks); it includes no Eigen or other inline code (and
  # not the precompiled headers), so no AVX copy of a shared inline function can reach other callers.
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
    set_source_files_properties(${PROJECT_SOURCE_DIR}/src/lanes/avx.cpp PROPERTIES
                                COMPILE_OPTIONS "-mavx;-mno-fma;-ffp-contract=off" SKIP_PRECOMPILE_HEADERS ON)
  endif()
  # Precompiled headers (build time only: the same headers, parsed once per target instead of once per file;
  # about 12 % off a cold Release build, where code generation rather than parsing takes most of the time).
  # The files with their own -ffp-contract=off (igrf.cpp, the lanes and the scalar code they match) are compiled
  # without them, so that no header's code comes in under other flags.
  if(SUNSIM_PCH)
    target_precompile_headers(adcs PRIVATE <Eigen/Dense> <nlohmann/json.hpp> <string> <vector> <sstream>)
    set_source_files_properties(${PROJECT_SOURCE_DIR}/src/igrf.cpp ${SUNSIM_NO_CONTRACT_SOURCES}
                                PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endif()
  # Position-independent, so that the Python module can link this very library (SUNSIM_PREBUILT_ADCS); without
  # semantic interposition calls inside the library stay direct and inlinable as in PIE code (a campaign case:
  # +0.2 % instructions, its time unchanged).
  set_target_properties(adcs PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(adcs PRIVATE -fno-semantic-interposition)
  endif()
endif()
add_library(adcs::adcs ALIAS adcs)  # the same name as the installed package's target

# --- app -----------------------------------------------------------------------
# --version: generated/sunsim_version.hpp is refreshed at every build from `git describe` (rewritten only when
# the description changes), the project version outside git (cmake/sunsim_version.cmake).
find_package(Git QUIET)
set(SUNSIM_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
add_custom_target(sunsim_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${SUNSIM_GENERATED_DIR}/sunsim_version.hpp
          -DPROJECT_VERSION=${PROJECT_VERSION} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
          -P ${PROJECT_SOURCE_DIR}/cmake/sunsim_version.cmake
  BYPRODUCTS ${SUNSIM_GENERATED_DIR}/sunsim_version.hpp
  VERBATIM)
# `sunsim schema` prints the config schema compiled into the binary.
add_custom_command(OUTPUT ${SUNSIM_GENERATED_DIR}/run_config_schema.cpp
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/schema/run-config.schema.json
          -DOUTPUT=${SUNSIM_GENERATED_DIR}/run_config_schema.cpp -DSYMBOL=run_config_schema_json
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/schema/run-config.schema.json ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  VERBATIM)
# `sunsim report --html` writes the page of web/ with the runs' data: the page's shell (HTML + bundled script and
# style) is made here at build time, `npm ci` (the versions pinned by web/package-lock.json) then web/build.mjs
# (esbuild) in ${PROJECT_BINARY_DIR}/web, and compiled in like the schema. Without Node.js and npm the C++ builds
# all the same and `--html` says how to get the page.
option(SUNSIM_HTML_REPORT "Bundle web/ for sunsim report --html (needs Node.js and npm at build time)" ON)
find_program(SUNSIM_NODE node)
find_program(SUNSIM_NPM npm)
set(SUNSIM_WEB_BUILD_DIR ${PROJECT_BINARY_DIR}/web)
set(SUNSIM_HAVE_WEB OFF)
file(MAKE_DIRECTORY ${SUNSIM_WEB_BUILD_DIR})
if(SUNSIM_HTML_REPORT AND SUNSIM_NODE AND SUNSIM_NPM)
  set(SUNSIM_HAVE_WEB ON)
  file(GLOB SUNSIM_WEB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/web/src/*)
  add_custom_command(OUTPUT ${SUNSIM_WEB_BUILD_DIR}/npm-ci.stamp
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/web/package.json ${PROJECT_SOURCE_DIR}/web/package-lock.json
            ${SUNSIM_WEB_BUILD_DIR}/
    COMMAND ${SUNSIM_NPM} ci --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${SUNSIM_WEB_BUILD_DIR}/npm-ci.stamp
    WORKING_DIRECTORY ${SUNSIM_WEB_BUILD_DIR}
    DEPENDS ${PROJECT_SOURCE_DIR}/web/package.json ${PROJECT_SOURCE_DIR}/web/package-lock.json
    COMMENT "npm ci: the HTML report's JavaScript packages (web/package-lock.json)"
    VERBATIM)
  add_custom_command(OUTPUT ${SUNSIM_WEB_BUILD_DIR}/report_shell.html
    COMMAND ${SUNSIM_NODE} ${PROJECT_SOURCE_DIR}/web/build.mjs --modules ${SUNSIM_WEB_BUILD_DIR}/node_modules
            --out ${SUNSIM_WEB_BUILD_DIR}/report_shell.html
    DEPENDS ${SUNSIM_WEB_SOURCES} ${PROJECT_SOURCE_DIR}/web/build.mjs ${SUNSIM_WEB_BUILD_DIR}/npm-ci.stamp
    COMMENT "web/build.mjs: the HTML report's page (esbuild bundle)"
    VERBATIM)
  set(SUNSIM_REPORT_SHELL ${SUNSIM_WEB_BUILD_DIR}/report_shell.html)
else()
  set(SUNSIM_REPORT_SHELL ${SUNSIM_WEB_BUILD_DIR}/report_shell_none.html)
  file(WRITE ${SUNSIM_REPORT_SHELL} "")
  message(STATUS "sunsim: Node.js/npm not found (or SUNSIM_HTML_REPORT=OFF): `sunsim report --html` will be unavailable")
endif()
add_custom_command(OUTPUT ${SUNSIM_GENERATED_DIR}/report_html_shell.cpp
  COMMAND ${CMAKE_COMMAND} -DINPUT=${SUNSIM_REPORT_SHELL} -DOUTPUT=${SUNSIM_GENERATED_DIR}/report_html_shell.cpp
          -DSYMBOL=report_html_shell -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${SUNSIM_REPORT_SHELL} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  VERBATIM)
file(GLOB SUNSIM_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/sunsim/*.cpp)
add_executable(sunsim ${SUNSIM_APP_SOURCES} ${SUNSIM_GENERATED_DIR}/run_config_schema.cpp
               ${SUNSIM_GENERATED_DIR}/report_html_shell.cpp)
add_dependencies(sunsim sunsim_version)
target_include_directories(sunsim PRIVATE ${SUNSIM_GENERATED_DIR})
target_link_libraries(sunsim PRIVATE adcs CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(sunsim PRIVATE ${SUNSIM_WARNINGS})
if(SUNSIM_UNITY AND SUNSIM_SANITIZE)
  set_target_properties(sunsim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${SUNSIM_UNITY_BATCH})
endif()
if(SUNSIM_PCH)
  target_precompile_headers(sunsim PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Dense> <string> <vector>
                            <iostream>)
endif()
# The data folder of a binary run from the build tree (the installed one looks beside itself first; see
# apps/sunsim/paths.cpp for the order).
target_compile_definitions(sunsim PRIVATE SUNSIM_BUILD_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# --- install: library + package config, headers, app, tables (cmake/SunsimInstall.cmake) ---------------------
if(NOT SUNSIM_PREBUILT_ADCS)  # an imported library is not installed from here
  include(${PROJECT_SOURCE_DIR}/cmake/SunsimInstall.cmake)
endif()

# --- tests ---------------------------------------------------------------------
if(SUNSIM_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  file(GLOB SUNSIM_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/test_*.cpp)
  add_executable(sunsim_tests ${PROJECT_SOURCE_DIR}/tests/main.cpp ${SUNSIM_TEST_SOURCES})
  target_link_libraries(sunsim_tests PRIVATE adcs Catch2::Catch2 nlohmann_json::nlohmann_json)
  target_include_directories(sunsim_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the config readers, tested directly
  target_compile_options(sunsim_tests PRIVATE ${SUNSIM_WARNINGS})
  if(SUNSIM_UNITY AND SUNSIM_SANITIZE)  # main.cpp compiles Catch2's implementation (CATCH_CONFIG_MAIN first): alone
    set_target_properties(sunsim_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${SUNSIM_UNITY_BATCH})
    set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/main.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endif()
  if(SUNSIM_PCH)  # main.cpp compiles Catch2's implementation (CATCH_CONFIG_MAIN before the include): not from the PCH
    target_precompile_headers(sunsim_tests PRIVATE <catch2/catch.hpp> <nlohmann/json.hpp> <Eigen/Dense> <cmath>
                              <string> <vector> <sstream> <fstream>)
    set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endif()
  target_compile_definitions(sunsim_tests PRIVATE
    SUNSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SUNSIM_BINARY="$<TARGET_FILE:sunsim>")
  add_dependencies(sunsim_tests sunsim)
  catch_discover_tests(sunsim_tests EXTRA_ARGS --warn NoTests)  # a name ctest mangles fails, not passes
  # The three longest tests carry their seconds as COST, so that a first ctest -j (no timings of its own yet, as
  # in CI) starts them first instead of last, beside the short ones.
  # The installed copy used from a project outside the tree (examples/custom_controller); plain builds only (a
  # sanitized libadcs.a would need the sanitizer runtime on the consumer's link line).
  if(NOT (SUNSIM_SANITIZE OR SUNSIM_FUZZ))
    add_test(NAME install_and_consume
      COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
              ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER} "$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>")
    set_tests_properties(install_and_consume PROPERTIES TIMEOUT 300 LABELS install COST 45)
  endif()
  # The HTML report in a real browser (web/test/browser.test.mjs): Debian's Chromium, headless, driven by
  # playwright-core from web/'s npm packages. Skipped, saying why, where Chromium or the page's bundle is missing.
  # Screenshots: ${PROJECT_BINARY_DIR}/browser-artifacts/.
  find_program(SUNSIM_CHROMIUM NAMES chromium chromium-browser)
  if(SUNSIM_HAVE_WEB AND SUNSIM_CHROMIUM)
    add_test(NAME browser_report
      COMMAND ${SUNSIM_NODE} ${PROJECT_SOURCE_DIR}/web/test/browser.test.mjs --sunsim $<TARGET_FILE:sunsim>
              --source ${PROJECT_SOURCE_DIR} --modules ${SUNSIM_WEB_BUILD_DIR}/node_modules
              --chromium ${SUNSIM_CHROMIUM} --artifacts ${PROJECT_BINARY_DIR}/browser-artifacts)
    set_tests_properties(browser_report PROPERTIES TIMEOUT 300 LABELS browser SKIP_RETURN_CODE 77 COST 25)
  else()
    set(why "Chromium not found (Debian package chromium; scripts/setup.sh installs it)")
    if(NOT SUNSIM_HAVE_WEB)
      set(why "the HTML report's page was not built (Node.js and npm not found, or SUNSIM_HTML_REPORT=OFF)")
    endif()
    add_test(NAME browser_report COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: browser_report: ${why}")
    set_tests_properties(browser_report PROPERTIES LABELS browser SKIP_REGULAR_EXPRESSION "SKIPPED")
  endif()
  # A campaign through a real single-node Slurm cluster started by the test (exit 77: skipped, no Slurm/root).
  add_test(NAME slurm_campaign COMMAND bash ${PROJECT_SOURCE_DIR}/tests/slurm_test.sh $<TARGET_FILE:sunsim>
           ${PROJECT_SOURCE_DIR})
  set_tests_properties(slurm_campaign PROPERTIES TIMEOUT 180 LABELS slurm SKIP_RETURN_CODE 77 COST 10)
endif()

# --- benchmarks ------------------------------------------------------------------
if(SUNSIM_BUILD_BENCH)
  file(GLOB SUNSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${SUNSIM_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE adcs)
    target_compile_options(${name} PRIVATE ${SUNSIM_WARNINGS})
    target_compile_definitions(${name} PRIVATE SUNSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               SUNSIM_BINARY_PATH="$<TARGET_FILE:sunsim>")
  endforeach()
endif()

# --- Python extension (pyproject.toml, python/) -------------------------------------------------------------------
if(SUNSIM_PYTHON)
  add_subdirectory(python)
endif()

# --- fuzzing (fuzz/run.sh) --------------------------------------------------------------------------------------
if(SUNSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
