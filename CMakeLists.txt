cmake_minimum_required(VERSION 3.25)
project(cdrheo VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Floating-point contraction off: results must not depend on whether the
# compiler fuses a*b+c (golden files, bit-identical scale invariance).
set(CDRHEO_FP_FLAGS "-ffp-contract=off")
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic ${CDRHEO_FP_FLAGS})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 QUIET CONFIG)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

# Code version for provenance: git describe at configure time, refreshed by
# the version target at every build.
add_custom_target(cdrheo_version ALL
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/cdrheo_version.hpp
          -DFLAGS=${CDRHEO_FP_FLAGS} -DCXX=${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}
          -DBUILD_FLAGS=${CMAKE_CXX_FLAGS_RELEASE}
          -P ${CMAKE_SOURCE_DIR}/paper_scripts/version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/cdrheo_version.hpp)

file(GLOB_RECURSE CDRHEO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
add_library(cdrheo STATIC ${CDRHEO_SOURCES})
add_dependencies(cdrheo cdrheo_version)
target_include_directories(cdrheo PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
target_include_directories(cdrheo SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(cdrheo PUBLIC Eigen3::Eigen GSL::gsl ${HDF5_C_LIBRARIES} Threads::Threads)
if(TARGET CLI11::CLI11)
  target_link_libraries(cdrheo PUBLIC CLI11::CLI11)
endif()

# One driver per paper figure: figures/NN_name/main.cpp -> executable figNN_name.
file(GLOB CDRHEO_FIGURE_DIRS LIST_DIRECTORIES true ${CMAKE_SOURCE_DIR}/figures/[0-9][0-9]_*)
set(CDRHEO_FIGURES "")
foreach(dir ${CDRHEO_FIGURE_DIRS})
  if(EXISTS ${dir}/main.cpp)
    get_filename_component(name ${dir} NAME)
    set(exe fig${name})
    add_executable(${exe} ${dir}/main.cpp)
    target_link_libraries(${exe} PRIVATE cdrheo)
    # The driver finds its gnuplot script (figures/NN_name/plot.gp) through this.
    target_compile_definitions(${exe} PRIVATE CDRHEO_FIGURE_DIR="${dir}")
    list(APPEND CDRHEO_FIGURES ${exe})
  endif()
endforeach()

# Tools (golden regeneration, benchmarks) live beside the figures.
file(GLOB CDRHEO_TOOLS ${CMAKE_SOURCE_DIR}/paper_scripts/tools/*.cpp ${CMAKE_SOURCE_DIR}/bench/*.cpp)
foreach(src ${CDRHEO_TOOLS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE cdrheo)
endforeach()

# What `make figures` needs (the drivers, cache_points, the report), without
# the unit tests and tools: 124 of the 284 s of a clean build here (2 cores).
add_custom_target(figure_programs DEPENDS ${CDRHEO_FIGURES} cache_points report)

enable_testing()
include(GoogleTest)
file(GLOB CDRHEO_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/unit/*.cpp)
add_executable(unit_tests ${CDRHEO_UNIT_TESTS})
target_link_libraries(unit_tests PRIVATE cdrheo GTest::gtest GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE CDRHEO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                              CDRHEO_BINARY_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Golden and command-line tests are declared in tests/CMakeLists.txt.
add_subdirectory(tests)
