cmake_minimum_required(VERSION 3.25)
project(Calvaria VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Craniofacial surgery planner for the desktop and the headset")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CALVARIA_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (on in CI)" OFF)
option(CALVARIA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CALVARIA_BUILD_TESTS "Build the test suite" ON)
option(CALVARIA_BUILD_BENCHMARKS "Build the benchmarks in bench/" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Compiler settings shared by every target of the project, as an interface target.
add_library(calvaria_options INTERFACE)
target_compile_options(calvaria_options INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${CALVARIA_WARNINGS_AS_ERRORS}>:-Werror>)
if(CALVARIA_SANITIZE)
  target_compile_options(calvaria_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(calvaria_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
# Debian's TeemConfig.cmake points into the package's build tree, so locate teem directly.
find_path(TEEM_INCLUDE_DIR teem/nrrd.h REQUIRED)
find_library(TEEM_LIBRARY teem REQUIRED)
add_library(Teem::teem UNKNOWN IMPORTED)
set_target_properties(Teem::teem PROPERTIES IMPORTED_LOCATION "${TEEM_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${TEEM_INCLUDE_DIR}")
find_package(ZLIB REQUIRED)
# DICOM: GDCM reads the slices and decodes every transfer syntax (JPEG, JPEG 2000, RLE) for us.
find_package(GDCM 3.0 REQUIRED)
# Debian's NIFTIConfig.cmake names /usr/lib instead of the multiarch folder, so locate nifti2 directly.
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)
add_library(Nifti::nifti2 UNKNOWN IMPORTED)
set_target_properties(Nifti::nifti2 PROPERTIES IMPORTED_LOCATION "${NIFTI2_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${NIFTI_INCLUDE_DIR}"
                      INTERFACE_LINK_LIBRARIES "${ZNZ_LIBRARY};ZLIB::ZLIB;m")
find_package(OpenSSL REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)  # the dev preset is Debug on purpose
find_package(CGAL 5.5 REQUIRED)
find_package(embree 3.13 REQUIRED)
find_package(OpenXR REQUIRED)

add_subdirectory(planning)
add_subdirectory(scene)
add_subdirectory(interaction)
add_subdirectory(shaders)
add_subdirectory(renderer)
add_subdirectory(xr)
add_subdirectory(app)

if(CALVARIA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CALVARIA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
