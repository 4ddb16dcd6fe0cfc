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

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

set(SUNSIM_WARNINGS -Wall -Wextra -Wpedantic)

# --- library -----------------------------------------------------------------
file(GLOB ADCS_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(adcs ${ADCS_SOURCES})
target_include_directories(adcs PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(adcs
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
          SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared
          SUNDIALS::sunnonlinsolfixedpoint_shared nlohmann_json::nlohmann_json)
target_compile_options(adcs PRIVATE ${SUNSIM_WARNINGS})
target_compile_definitions(adcs PRIVATE
  SUNSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# --- app -----------------------------------------------------------------------
find_package(Git QUIET)
set(SUNSIM_GIT_DESCRIBE "${PROJECT_VERSION}")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --tags
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE _gd
    OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _gr)
  if(_gr EQUAL 0 AND _gd)
    set(SUNSIM_GIT_DESCRIBE "${PROJECT_VERSION}-${_gd}")
  endif()
endif()
file(GLOB SUNSIM_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/sunsim/*.cpp)
add_executable(sunsim ${SUNSIM_APP_SOURCES})
target_link_libraries(sunsim PRIVATE adcs CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(sunsim PRIVATE ${SUNSIM_WARNINGS})
target_compile_definitions(sunsim PRIVATE
  SUNSIM_VERSION="${SUNSIM_GIT_DESCRIBE}"
  SUNSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# --- tests ---------------------------------------------------------------------
if(SUNSIM_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  file(GLOB SUNSIM_TEST_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/test_*.cpp)
  add_executable(sunsim_tests ${PROJECT_SOURCE_DIR}/tests/main.cpp ${SUNSIM_TEST_SOURCES})
  target_link_libraries(sunsim_tests PRIVATE adcs Catch2::Catch2 nlohmann_json::nlohmann_json)
  target_compile_options(sunsim_tests PRIVATE ${SUNSIM_WARNINGS})
  target_compile_definitions(sunsim_tests PRIVATE
    SUNSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SUNSIM_BINARY="$<TARGET_FILE:sunsim>")
  add_dependencies(sunsim_tests sunsim)
  catch_discover_tests(sunsim_tests)
endif()

# --- benchmarks ------------------------------------------------------------------
if(SUNSIM_BUILD_BENCH)
  file(GLOB SUNSIM_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${SUNSIM_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE adcs)
    target_compile_options(${name} PRIVATE ${SUNSIM_WARNINGS})
    target_compile_definitions(${name} PRIVATE SUNSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
