cmake_minimum_required(VERSION 3.25)
project(tirewear VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TIREWEAR_WERROR "Treat warnings as errors" OFF)
option(TIREWEAR_BUILD_TESTS "Build unit tests" ON)
option(TIREWEAR_BUILD_BENCH "Build Google Benchmark programs" ON)
# The Python module (python/, docs/python.md): pybind11 from Debian's pybind11-dev, built for
# Debian's interpreter /usr/bin/python3 into build/<preset>/python/tirewear/ (PYTHONPATH). The
# sanitizer and fuzz presets turn it off (a sanitized module would need the runtime preloaded).
option(TIREWEAR_PYTHON "Build the Python module tirewear (pybind11)" ON)
# libFuzzer targets (fuzz/, README "Fuzzing"): needs clang; the preset `fuzz` sets the compiler
# and compiles every library with -fsanitize=fuzzer-no-link,address,undefined.
option(TIREWEAR_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
# Data from other projects (drive cycles, .tir files, reference outputs) is never copied into
# the repository: tests that need it read it from this directory, overridden at run time by
# the environment variable TIREWEAR_DATA_DIR, and skip (saying so) where it is absent.
set(TIREWEAR_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH  # standalone-guard: allow
  "Directory of external reference data (default: the shared data folder beside the checkout)")

find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
# pugixml (libpugixml-dev): GPX 1.1 tracks in io/route_file.
find_package(pugixml REQUIRED)
# NLopt from Debian's libnlopt-cxx-dev (least squares in tirewear fit-tire); its config sits in
# cmake/nlopt_cxx beside the C library's cmake/nlopt, so point at it first.
find_package(NLopt REQUIRED CONFIG
  HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)
if(TARGET NLopt::nlopt_cxx)
  set(TIREWEAR_NLOPT NLopt::nlopt_cxx)
else()
  set(TIREWEAR_NLOPT NLopt::nlopt)
endif()

if(TIREWEAR_PYTHON)
  # The static libraries go into a shared Python extension: position-independent code.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_library(tirewear_warnings INTERFACE)
target_compile_options(tirewear_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion
  # GCC 12 at -O3 reports false -Wrestrict positives inside std::string (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(TIREWEAR_WERROR)
  target_compile_options(tirewear_warnings INTERFACE -Werror)
endif()

# The default scenario is embedded in the binary (tirewear run with no argument).
file(READ ${CMAKE_SOURCE_DIR}/scenarios/r25b_drum.toml TIREWEAR_DEFAULT_SCENARIO_TEXT)
configure_file(${CMAKE_SOURCE_DIR}/cmake/default_scenario.h.in
  ${CMAKE_BINARY_DIR}/generated/tirewear/default_scenario.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/scenarios/r25b_drum.toml)

# The HTML report (jobs/report.h, docs/report.md): its own script and style are compiled in;
# the plotting libraries (vega, vega-lite, vega-embed from npm, package-lock.json, installed by
# scripts/install_deps.sh) are read at run time from this folder, overridden by the environment
# variable TIREWEAR_WEB_DIR.
set(TIREWEAR_WEB_DIR "${CMAKE_SOURCE_DIR}/node_modules" CACHE PATH
  "Folder of the report's npm libraries (node_modules of the source tree)")
file(READ ${CMAKE_SOURCE_DIR}/web/report.js TIREWEAR_REPORT_JS)
file(READ ${CMAKE_SOURCE_DIR}/web/report.css TIREWEAR_REPORT_CSS)
configure_file(${CMAKE_SOURCE_DIR}/cmake/report_template.h.in
  ${CMAKE_BINARY_DIR}/generated/tirewear/report_template.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/web/report.js ${CMAKE_SOURCE_DIR}/web/report.css)

# One library per package, in dependency order (docs/architecture.md). Each package gets its
# own include directory (a link to src/tirewear/<pkg> under build/include/<pkg>/tirewear/), and
# a library sees only its own and those of the packages it links: an upward include, say
# tire/ including sim/, fails to compile.
set(TIREWEAR_PACKAGES common road tire thermal wear vehicle sim io jobs)
set(TIREWEAR_DEPS_common)
set(TIREWEAR_DEPS_road common)
set(TIREWEAR_DEPS_tire common)
set(TIREWEAR_DEPS_thermal common)
set(TIREWEAR_DEPS_wear common)
set(TIREWEAR_DEPS_vehicle road common)
set(TIREWEAR_DEPS_sim vehicle road tire thermal wear common)
set(TIREWEAR_DEPS_io sim)
set(TIREWEAR_DEPS_jobs io)
set(TIREWEAR_EXTERNAL_common fmt::fmt)
set(TIREWEAR_EXTERNAL_io tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt
  pugixml::pugixml)
set(TIREWEAR_EXTERNAL_jobs TBB::tbb nlohmann_json::nlohmann_json ${TIREWEAR_NLOPT})
foreach(pkg ${TIREWEAR_PACKAGES})
  set(inc ${CMAKE_BINARY_DIR}/include/${pkg})
  file(MAKE_DIRECTORY ${inc}/tirewear)
  if(NOT EXISTS ${inc}/tirewear/${pkg})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/tirewear/${pkg} ${inc}/tirewear/${pkg} SYMBOLIC)
  endif()
  file(GLOB pkg_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/tirewear/${pkg}/*.cc
    ${CMAKE_SOURCE_DIR}/src/tirewear/${pkg}/*/*.cc)
  list(FILTER pkg_sources EXCLUDE REGEX "/test/")
  add_library(tirewear_${pkg} STATIC ${pkg_sources})
  target_include_directories(tirewear_${pkg} PUBLIC ${inc})
  set(deps)
  foreach(d ${TIREWEAR_DEPS_${pkg}})
    list(APPEND deps tirewear_${d})
  endforeach()
  target_link_libraries(tirewear_${pkg} PUBLIC ${deps} ${TIREWEAR_EXTERNAL_${pkg}} Eigen3::Eigen
    PRIVATE tirewear_warnings)
endforeach()
# The car's route files may name the external data directory ("data:cycles/...", io/scenario_file.cc).
target_compile_definitions(tirewear_io PRIVATE TIREWEAR_DEFAULT_DATA_DIR="${TIREWEAR_DATA_DIR}")
target_include_directories(tirewear_jobs PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_compile_definitions(tirewear_jobs PRIVATE TIREWEAR_DEFAULT_WEB_DIR="${TIREWEAR_WEB_DIR}")
add_library(tirewear_core INTERFACE)
target_link_libraries(tirewear_core INTERFACE tirewear_jobs)

add_executable(tirewear apps/tirewear/main.cc)
target_include_directories(tirewear PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(tirewear PRIVATE tirewear_jobs CLI11::CLI11 fmt::fmt tirewear_warnings)

if(TIREWEAR_PYTHON)
  # Debian's interpreter first: python3-numpy, -pandas, -pytest and -distributed install there,
  # while a python3 earlier on PATH (a virtualenv, pyenv) may lack them.
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the module")
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 REQUIRED CONFIG)
  set(TIREWEAR_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
  pybind11_add_module(tirewear_python_core MODULE python/core.cc)
  set_target_properties(tirewear_python_core PROPERTIES OUTPUT_NAME _core
    LIBRARY_OUTPUT_DIRECTORY ${TIREWEAR_PYTHON_DIR}/tirewear)
  target_include_directories(tirewear_python_core PRIVATE ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(tirewear_python_core PRIVATE tirewear_jobs tirewear_warnings)
  # The package's Python files beside the extension, copied at every build.
  file(GLOB TIREWEAR_PY_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/tirewear/*.py)
  set(py_copies)
  foreach(f ${TIREWEAR_PY_FILES})
    get_filename_component(n ${f} NAME)
    add_custom_command(OUTPUT ${TIREWEAR_PYTHON_DIR}/tirewear/${n}
      COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${TIREWEAR_PYTHON_DIR}/tirewear/${n}
      DEPENDS ${f})
    list(APPEND py_copies ${TIREWEAR_PYTHON_DIR}/tirewear/${n})
  endforeach()
  add_custom_target(tirewear_python ALL DEPENDS tirewear_python_core ${py_copies})
  # The command line hands `sweep --dask` to the module (apps/tirewear/main.cc).
  target_compile_definitions(tirewear PRIVATE
    TIREWEAR_PYTHON_EXECUTABLE="${Python_EXECUTABLE}"
    TIREWEAR_PYTHON_PATH="${TIREWEAR_PYTHON_DIR}")
endif()

if(TIREWEAR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  foreach(pkg ${TIREWEAR_PACKAGES})
    file(GLOB pkg_tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/tirewear/${pkg}/test/*_test.cc)
    if(pkg_tests)
      add_executable(${pkg}_tests ${pkg_tests})
      target_link_libraries(${pkg}_tests PRIVATE tirewear_${pkg} GTest::gtest_main GTest::gmock
        tirewear_warnings)
      # Tests link their own package and whatever they need above it to set up a case.
      target_compile_definitions(${pkg}_tests PRIVATE
        TIREWEAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
        TIREWEAR_BINARY="$<TARGET_FILE:tirewear>"
        TIREWEAR_DEFAULT_DATA_DIR="${TIREWEAR_DATA_DIR}"
        TIREWEAR_VERSION="${PROJECT_VERSION}")
      add_dependencies(${pkg}_tests tirewear)
      # jobs/ runs whole scenarios: labelled "scenario" so the sanitizer build can skip them.
      if(pkg STREQUAL "jobs")
        set(pkg_label scenario)
      else()
        set(pkg_label unit)
      endif()
      # A test suite named *KnownGap* holds a source's criterion that the model does not meet
      # yet (the reason is in the test): label known_gap, excluded by the test presets.
      gtest_discover_tests(${pkg}_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-*KnownGap*.*"
        PROPERTIES TIMEOUT 900 LABELS ${pkg_label})
      gtest_discover_tests(${pkg}_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "*KnownGap*.*"
        PROPERTIES TIMEOUT 900 LABELS "known_gap;${pkg_label}")
    endif()
  endforeach()

  # Every CSV the tool writes, read by pandas with default options (tests/check_csv_pandas.py;
  # skipped, exit 77, where pandas is missing). Debian's interpreter first: python3-pandas
  # installs there, while a python3 earlier on PATH (a virtualenv, pyenv) may lack it.
  find_program(TIREWEAR_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  find_program(TIREWEAR_PYTHON3 NAMES python3)
  if(TIREWEAR_PYTHON3)
    add_test(NAME csv.pandas_reads_every_csv COMMAND ${TIREWEAR_PYTHON3}
      ${CMAKE_SOURCE_DIR}/tests/check_csv_pandas.py $<TARGET_FILE:tirewear>)
    set_tests_properties(csv.pandas_reads_every_csv PROPERTIES LABELS scenario
      SKIP_RETURN_CODE 77 TIMEOUT 900)
  endif()

  # The Python tests (tests/python/test_*.py, pytest from python3-pytest): one ctest per file,
  # python.<file stem>, label "scenario" (they run whole scenarios); test_module.py and
  # test_report_browser.py run together as python.scenarios, in one pytest process, so that
  # they share the command line's runs of every bundled scenario (conftest.py cli_runs).
  if(TIREWEAR_PYTHON)
    file(GLOB py_tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/python/test_*.py)
    set(py_shared ${CMAKE_SOURCE_DIR}/tests/python/test_module.py
      ${CMAKE_SOURCE_DIR}/tests/python/test_report_browser.py)
    list(REMOVE_ITEM py_tests ${py_shared})
    set(py_runs)
    foreach(t ${py_tests})
      get_filename_component(stem ${t} NAME_WE)
      string(REGEX REPLACE "^test_" "" stem ${stem})
      list(APPEND py_runs "${stem}|${t}")
    endforeach()
    string(REPLACE ";" "|" py_shared_joined "${py_shared}")
    list(APPEND py_runs "scenarios|${py_shared_joined}")
    foreach(run ${py_runs})
      string(REPLACE "|" ";" run ${run})
      list(POP_FRONT run stem)
      add_test(NAME python.${stem} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
        -rs ${run} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
      # COST: ctest starts the costliest tests first (it has no timings in a fresh build), so
      # that these long runs overlap the many short ones rather than trail them.
      set_tests_properties(python.${stem} PROPERTIES LABELS scenario TIMEOUT 1800 COST 1000
        ENVIRONMENT "PYTHONPATH=${TIREWEAR_PYTHON_DIR};TIREWEAR_BINARY=$<TARGET_FILE:tirewear>;TIREWEAR_SOURCE_DIR=${CMAKE_SOURCE_DIR};TIREWEAR_DATA_DIR=${TIREWEAR_DATA_DIR};TIREWEAR_ARTIFACT_DIR=${CMAKE_BINARY_DIR}/test_artifacts/report;PYTHONDONTWRITEBYTECODE=1")
    endforeach()
    set_tests_properties(python.scenarios PROPERTIES COST 2000)
  endif()

  # The package order holds: tire/ cannot include sim/ (the compiler does not find the
  # header), while it can include common/ (the control case).
  set(order_flags -std=c++20 -fsyntax-only -I${CMAKE_BINARY_DIR}/include/tire
    -I${CMAKE_BINARY_DIR}/include/common)
  add_test(NAME package_order.upward_include_fails COMMAND ${CMAKE_CXX_COMPILER} ${order_flags}
    ${CMAKE_SOURCE_DIR}/cmake/package_order/upward_include.cc)
  set_tests_properties(package_order.upward_include_fails PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "tirewear/sim/wheel_corner.h: No such file")
  add_test(NAME package_order.downward_include_compiles COMMAND ${CMAKE_CXX_COMPILER}
    ${order_flags} ${CMAKE_SOURCE_DIR}/cmake/package_order/downward_include.cc)
  set_tests_properties(package_order.downward_include_compiles PROPERTIES LABELS unit)
endif()

# The reader fuzz targets (fuzz/*_fuzz.cc). Each is built twice where asked: as a libFuzzer
# program (TIREWEAR_FUZZ, clang) and, with tests, as a replay program (fuzz/replay_main.cc, no
# libFuzzer, any compiler) that the ctest fuzz_replay.<target> runs over the committed seed
# corpus fuzz/corpus/<target>/ -- so the corpus also runs in the GCC release and asan builds.
set(TIREWEAR_FUZZ_TARGETS scenario sweep vehicle trace road tir)
if(TIREWEAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TIREWEAR_FUZZ needs clang (libFuzzer); use the preset fuzz")
  endif()
  foreach(target ${TIREWEAR_FUZZ_TARGETS})
    add_executable(fuzz_${target} fuzz/${target}_fuzz.cc)
    target_link_libraries(fuzz_${target} PRIVATE tirewear_io tirewear_warnings)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
endif()
if(TIREWEAR_BUILD_TESTS)
  foreach(target ${TIREWEAR_FUZZ_TARGETS})
    add_executable(fuzz_replay_${target} fuzz/${target}_fuzz.cc fuzz/replay_main.cc)
    target_link_libraries(fuzz_replay_${target} PRIVATE tirewear_io tirewear_warnings)
    add_test(NAME fuzz_replay.${target} COMMAND fuzz_replay_${target}
      ${CMAKE_SOURCE_DIR}/fuzz/corpus/${target})
    set_tests_properties(fuzz_replay.${target} PROPERTIES LABELS unit TIMEOUT 300)
  endforeach()
endif()

if(TIREWEAR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*_bench.cc)
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE tirewear_core benchmark::benchmark tirewear_warnings)
    target_compile_definitions(${name} PRIVATE TIREWEAR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      TIREWEAR_DEFAULT_DATA_DIR="${TIREWEAR_DATA_DIR}")
  endforeach()
endif()
