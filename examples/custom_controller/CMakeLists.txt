# A project outside the sunsim tree that uses the installed library: find_package(adcs CONFIG) gives adcs::adcs
# and adcs_DATA_DIR (the installed IGRF tables). Build it against an installed sunsim:
#   cmake -S examples/custom_controller -B build-example -DCMAKE_PREFIX_PATH=<sunsim prefix>
#   cmake --build build-example && build-example/custom_controller
cmake_minimum_required(VERSION 3.16)
project(custom_controller LANGUAGES CXX)

find_package(adcs 0.1 CONFIG REQUIRED)

add_executable(custom_controller main.cpp)
target_compile_features(custom_controller PRIVATE cxx_std_17)
target_link_libraries(custom_controller PRIVATE adcs::adcs)
target_compile_definitions(custom_controller PRIVATE ADCS_DATA_DIR="${adcs_DATA_DIR}")
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(custom_controller PRIVATE -Wall -Wextra -Wpedantic)
endif()
