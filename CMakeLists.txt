# hyperspring: hyperelliptic potential + virtual spring path optimisation for
# two-robot cooperative transport. Core C++17 library on Eigen 3.4 (public) and
# Box2D 2.4.1 (private, only in the simulator's world adapter).
cmake_minimum_required(VERSION 3.21)
project(hyperspring VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The closed-loop simulator (hyperspring::simulator: the Box2D world, lasers, localisation,
# replanning, Simulator, run_batch) is an optional component; only it needs Box2D. The
# tests and benchmarks exercise it, so they default to ON only with it (and top level).
option(HYPERSPRING_WITH_SIMULATOR "Build the closed-loop simulator component (needs Box2D)" ON)
if(PROJECT_IS_TOP_LEVEL AND HYPERSPRING_WITH_SIMULATOR)
  set(_hyperspring_dev_default ON)
else()
  set(_hyperspring_dev_default OFF)
endif()
option(HYPERSPRING_BUILD_TESTS "Build the GoogleTest suite" ${_hyperspring_dev_default})
option(HYPERSPRING_BUILD_PYTHON "Build the pybind11 module hyperspring._core" OFF)
option(HYPERSPRING_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${_hyperspring_dev_default})
option(HYPERSPRING_BUILD_EXAMPLES "Build the C++ examples in-tree" ${PROJECT_IS_TOP_LEVEL})
option(HYPERSPRING_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Shared libraries (libhyperspring.so, libhyperspring_io.so) instead of static ones; only the
# hyperspring namespace is exported (cmake/hyperspring_exports.map). The Python module always
# links the static ones (the wheel carries a single self-contained extension).
option(HYPERSPRING_BUILD_SHARED "Build hyperspring::hyperspring and hyperspring::io as shared libraries" OFF)
if(HYPERSPRING_BUILD_SHARED AND HYPERSPRING_BUILD_PYTHON)
  message(FATAL_ERROR "HYPERSPRING_BUILD_SHARED=ON and HYPERSPRING_BUILD_PYTHON=ON: the Python module links "
    "the static libraries; configure the shared C++ build separately")
endif()

# ccache, when installed, caches compilations across the several builds a test run makes
# (Release, sanitizers, shared libraries, the wheel); HYPERSPRING_CCACHE=OFF turns it off.
option(HYPERSPRING_CCACHE "Compile through ccache when it is installed" ON)
if(HYPERSPRING_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(HYPERSPRING_CCACHE_PROGRAM ccache)
  if(HYPERSPRING_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER "${HYPERSPRING_CCACHE_PROGRAM}")
  endif()
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(${PROJECT_SOURCE_DIR}/cmake/ProjectWarnings.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(HYPERSPRING_WITH_SIMULATOR)
  find_package(box2d 2.4 REQUIRED)
elseif(HYPERSPRING_BUILD_TESTS OR HYPERSPRING_BUILD_BENCHMARKS OR HYPERSPRING_BUILD_PYTHON)
  message(FATAL_ERROR "HYPERSPRING_WITH_SIMULATOR=OFF: the tests, the benchmarks and the Python module need the "
    "simulator; configure with -DHYPERSPRING_BUILD_TESTS=OFF -DHYPERSPRING_BUILD_BENCHMARKS=OFF "
    "-DHYPERSPRING_BUILD_PYTHON=OFF")
endif()
find_package(Threads REQUIRED)
# OMPL (optional): the SE(2) planner (src/planning/se2_planner.cpp). Without it plan_se2 throws.
find_package(ompl QUIET)
option(HYPERSPRING_WITH_OMPL "Build the SE(2) planner with OMPL" ${OMPL_FOUND})
if(HYPERSPRING_WITH_OMPL)
  find_package(ompl REQUIRED)
  include(${PROJECT_SOURCE_DIR}/cmake/hyperspringOmpl.cmake)
endif()

if(HYPERSPRING_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(yaml-cpp 0.6 REQUIRED)

# A static library of the package, position-independent (the Python module links it), or with
# HYPERSPRING_BUILD_SHARED a shared one (versioned, exporting only namespace hyperspring):
# `target`, aliased and exported as hyperspring::<export_name>, file lib<output_name>.a / .so.
function(hyperspring_static_library target export_name output_name)
  if(HYPERSPRING_BUILD_SHARED)
    add_library(${target} SHARED ${ARGN})
    # Installed, each library finds its siblings in its own folder (libhyperspring_simulator.so and
    # libhyperspring_io.so need libhyperspring.so), so a prefix outside the loader's search path
    # works without LD_LIBRARY_PATH even for a program that does not link the core directly.
    if(APPLE)
      set(_hyperspring_origin "@loader_path")
    else()
      set(_hyperspring_origin "$ORIGIN")
    endif()
    set_target_properties(${target} PROPERTIES VERSION ${PROJECT_VERSION}
      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR} WINDOWS_EXPORT_ALL_SYMBOLS ON
      INSTALL_RPATH "${_hyperspring_origin}")
    if(NOT APPLE AND NOT WIN32)
      target_link_options(${target} PRIVATE
        "LINKER:--version-script=${PROJECT_SOURCE_DIR}/cmake/hyperspring_exports.map"
        $<$<NOT:$<BOOL:${HYPERSPRING_SANITIZE}>>:LINKER:--no-undefined>)
      set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/hyperspring_exports.map)
    endif()
  else()
    add_library(${target} STATIC ${ARGN})
  endif()
  add_library(hyperspring::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME ${output_name}
    POSITION_INDEPENDENT_CODE ON
    EXPORT_NAME ${export_name})
endfunction()

file(GLOB_RECURSE HYPERSPRING_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER HYPERSPRING_SOURCES EXCLUDE REGEX "/src/io/")
# The simulator component: the files that own or read the Box2D world (robot models see it
# only through sim/robot_world.hpp, so that they and the scene validation stay in the core).
set(HYPERSPRING_SIMULATOR_SOURCES)
foreach(name box2d_world laser_index simulator laser_sensor replanner localizer map_correction_localizer ekf_localizer clearance_monitor
        run_batch safety_system safety_monitor mover_system mover_tracking path_scans)
  list(APPEND HYPERSPRING_SIMULATOR_SOURCES ${PROJECT_SOURCE_DIR}/src/sim/${name}.cpp)
endforeach()
list(REMOVE_ITEM HYPERSPRING_SOURCES ${HYPERSPRING_SIMULATOR_SOURCES})
hyperspring_static_library(hyperspring_core hyperspring hyperspring ${HYPERSPRING_SOURCES})
target_compile_features(hyperspring_core PUBLIC cxx_std_17)
target_include_directories(hyperspring_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Private headers (kernels, point grid, validation helpers) live in src/ only and
# are not part of the API: the installed headers compile without them
# (cpp_tests/method/test_public_headers.cpp).
target_include_directories(hyperspring_core PRIVATE ${PROJECT_SOURCE_DIR}/src)
# In-tree consumers that test or bind internals (cpp_tests, benchmarks, bindings)
# link this too; it is never installed.
add_library(hyperspring_private INTERFACE)
target_include_directories(hyperspring_private INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hyperspring_private INTERFACE hyperspring_core)
target_link_libraries(hyperspring_core PUBLIC Eigen3::Eigen Threads::Threads)
hyperspring_warnings(hyperspring_core)
set(HYPERSPRING_INSTALL_TARGETS hyperspring_core)
if(HYPERSPRING_WITH_SIMULATOR)
  hyperspring_static_library(hyperspring_simulator simulator hyperspring_simulator ${HYPERSPRING_SIMULATOR_SOURCES})
  target_include_directories(hyperspring_simulator PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(hyperspring_simulator PUBLIC hyperspring_core PRIVATE box2d::box2d)
  hyperspring_warnings(hyperspring_simulator)
  target_link_libraries(hyperspring_private INTERFACE hyperspring_simulator)
  list(APPEND HYPERSPRING_INSTALL_TARGETS hyperspring_simulator)
endif()
if(HYPERSPRING_WITH_OMPL)
  target_link_libraries(hyperspring_core PRIVATE hyperspring::ompl)
  target_compile_definitions(hyperspring_core PRIVATE HYPERSPRING_WITH_OMPL=1)
else()
  target_compile_definitions(hyperspring_core PRIVATE HYPERSPRING_WITH_OMPL=0)
endif()

# hyperspring::io: scenario files and ROS maps (yaml-cpp), on top of the core.
file(GLOB HYPERSPRING_IO_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/io/*.cpp)
hyperspring_static_library(hyperspring_io io hyperspring_io ${HYPERSPRING_IO_SOURCES})
target_include_directories(hyperspring_io PRIVATE ${PROJECT_SOURCE_DIR}/src)
# yaml-cpp is an implementation detail, but the static library's link interface names it.
target_link_libraries(hyperspring_io PUBLIC hyperspring_core PRIVATE yaml-cpp)
hyperspring_warnings(hyperspring_io)

# ---- install + exported CMake package (find_package(hyperspring CONFIG)) ----
if(NOT SKBUILD)
  install(TARGETS ${HYPERSPRING_INSTALL_TARGETS} hyperspring_io EXPORT hyperspringTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY include/hyperspring DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT hyperspringTargets NAMESPACE hyperspring::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hyperspring)
  configure_package_config_file(cmake/hyperspringConfig.cmake.in
    ${PROJECT_BINARY_DIR}/hyperspringConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hyperspring)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/hyperspringConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/hyperspringConfig.cmake
    ${PROJECT_BINARY_DIR}/hyperspringConfigVersion.cmake
    ${PROJECT_SOURCE_DIR}/cmake/hyperspringOmpl.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hyperspring)
endif()

if(HYPERSPRING_BUILD_TESTS)
  enable_testing()
  add_subdirectory(cpp_tests)
endif()

if(HYPERSPRING_BUILD_BENCHMARKS AND EXISTS ${PROJECT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()

if(HYPERSPRING_BUILD_EXAMPLES)
  # examples/ is also a standalone project built against an installed package.
  add_subdirectory(examples)
endif()

if(HYPERSPRING_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.12 CONFIG REQUIRED)
  file(GLOB HYPERSPRING_BINDINGS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/bindings/*.cpp)
  pybind11_add_module(_core ${HYPERSPRING_BINDINGS})
  target_link_libraries(_core PRIVATE hyperspring_core hyperspring_io hyperspring_private)
  hyperspring_warnings(_core)
  target_compile_definitions(_core PRIVATE HYPERSPRING_VERSION="${PROJECT_VERSION}")
  install(TARGETS _core LIBRARY DESTINATION hyperspring COMPONENT python)
  # Package data: every shipped scenario, family, map and data folder, and the
  # file-format documents `hyperspring scenarios --format` prints (python/hyperspring/shipped.py).
  install(DIRECTORY scenarios/ DESTINATION hyperspring/scenarios COMPONENT python)
  install(FILES docs/scenarios.md docs/evaluation.md DESTINATION hyperspring/docs COMPONENT python)
  # The examples (`hyperspring examples` lists and copies them; each runs on its own).
  install(DIRECTORY examples/ DESTINATION hyperspring/examples COMPONENT python
          FILES_MATCHING PATTERN "*.py" PATTERN "*.cpp" PATTERN "CMakeLists.txt")
endif()
