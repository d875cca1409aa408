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
find_package(tomlplusplus REQUIRED)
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

# ---- The layers of src/ (src/layers.txt) ------------------------------------
# One library per folder, cdrheo_<layer>. Each is compiled against a view of
# src/ (build/layers/<layer>/) holding links to its own folder and to the
# layers it may use, directly or through them: an include of any other
# layer's header does not compile.
file(STRINGS ${CMAKE_SOURCE_DIR}/src/layers.txt CDRHEO_LAYER_LINES REGEX "^[a-z]")
set(CDRHEO_LAYERS "")
set(CDRHEO_SIMULATION_LAYERS "")
foreach(line IN LISTS CDRHEO_LAYER_LINES)
  string(REGEX REPLACE "[ \t]+" ";" words "${line}")
  list(POP_FRONT words layer kind)
  set(reach "")
  foreach(dep IN LISTS words)
    if(NOT dep IN_LIST CDRHEO_LAYERS)
      message(FATAL_ERROR "src/layers.txt: ${layer} uses ${dep}, which is not a layer declared above it")
    endif()
    list(APPEND reach ${dep} ${CDRHEO_REACH_${dep}})
  endforeach()
  list(REMOVE_DUPLICATES reach)
  set(CDRHEO_REACH_${layer} ${reach})
  list(APPEND CDRHEO_LAYERS ${layer})
  if(kind STREQUAL "simulation")
    list(APPEND CDRHEO_SIMULATION_LAYERS ${layer})
  endif()
  set(view ${CMAKE_BINARY_DIR}/layers/${layer})
  file(REMOVE_RECURSE ${view})
  file(MAKE_DIRECTORY ${view})
  foreach(l IN LISTS reach ITEMS ${layer})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${l} ${view}/${l} SYMBOLIC)
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${layer}/*.cpp)
  if(sources)
    add_library(cdrheo_${layer} STATIC ${sources})
    target_include_directories(cdrheo_${layer} PRIVATE ${view})
    foreach(dep IN LISTS words)
      target_link_libraries(cdrheo_${layer} PUBLIC cdrheo_${dep})
    endforeach()
  else()  # header-only
    add_library(cdrheo_${layer} INTERFACE)
    foreach(dep IN LISTS words)
      target_link_libraries(cdrheo_${layer} INTERFACE cdrheo_${dep})
    endforeach()
  endif()
endforeach()
# What the layers need from outside, where they need it.
target_link_libraries(cdrheo_core PUBLIC Threads::Threads)
target_link_libraries(cdrheo_contact PRIVATE Eigen3::Eigen)
target_link_libraries(cdrheo_measure PRIVATE Eigen3::Eigen GSL::gsl)
target_link_libraries(cdrheo_theory PRIVATE GSL::gsl)
target_include_directories(cdrheo_io SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_include_directories(cdrheo_io PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(cdrheo_io PUBLIC ${HDF5_C_LIBRARIES})
add_dependencies(cdrheo_io cdrheo_version)
if(TARGET CLI11::CLI11)
  target_link_libraries(cdrheo_cli PUBLIC CLI11::CLI11)
endif()
# Study files are TOML, read with toml++ (study/study_file.cpp); the shipped
# studies (--preset NAME) live in studies/.
target_link_libraries(cdrheo_study PRIVATE tomlplusplus::tomlplusplus)
target_compile_definitions(cdrheo_study PRIVATE CDRHEO_STUDY_DIR="${CMAKE_SOURCE_DIR}/studies")
# Everything above the layers (figures, tools, benchmarks, tests) may use all of them.
add_library(cdrheo INTERFACE)
target_include_directories(cdrheo INTERFACE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(cdrheo INTERFACE cdrheo_figkit cdrheo_report)

# The Siconos fc2d problem format and its adapter to the NLGS: benchmark code.
add_library(cdrheo_fc2d STATIC ${CMAKE_SOURCE_DIR}/bench/fc2d/fc2d_problem.cpp ${CMAKE_SOURCE_DIR}/bench/fc2d/fc2d_system.cpp)
target_include_directories(cdrheo_fc2d PUBLIC ${CMAKE_SOURCE_DIR}/bench PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(cdrheo_fc2d PUBLIC cdrheo_contact)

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
  target_link_libraries(${name} PRIVATE cdrheo cdrheo_fc2d)
endforeach()

# What `make figures` needs (the drivers, cache_points, the report), without
# the unit tests and tools: 124 of the 284 s of a clean build here (2 cores).
add_custom_target(figure_programs DEPENDS ${CDRHEO_FIGURES} cache_points report)

enable_testing()
include(GoogleTest)
file(GLOB CDRHEO_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/unit/*.cpp)
add_executable(unit_tests ${CDRHEO_UNIT_TESTS})
target_link_libraries(unit_tests PRIVATE cdrheo cdrheo_fc2d GTest::gtest GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE CDRHEO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                              CDRHEO_BINARY_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Golden and command-line tests are declared in tests/CMakeLists.txt.
add_subdirectory(tests)
