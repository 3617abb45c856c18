cmake_minimum_required(VERSION 3.25)
project(spatiallidar_studio VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SL_WITH_TORCH "Build the SpatialLiDAR-LM network (libtorch)" ON)
option(SL_WITH_GUI "Build the desktop studio (ImGui + GLFW)" ON)
option(SL_SANITIZE "Build with ASan + UBSan" OFF)
option(SL_FUZZ "Build libFuzzer targets (clang only)" OFF)

if(SL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(cmake/helpers.cmake)

# All dependencies are Debian packages (see scripts/setup.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(model)
add_subdirectory(viz)
add_subdirectory(app)
add_subdirectory(tests)
# sl_net is compiled -fPIC because it goes into a run-time module (app/cli, sl_add_module);
# the tests that reuse its precompiled header must be compiled -fPIC too (not an
# executable's -fPIE) for GCC to accept it.
foreach(t test_net_unit test_net_train)
  if(TARGET ${t})
    target_compile_options(${t} PRIVATE -fPIC)
  endif()
endforeach()
add_subdirectory(bench)
add_subdirectory(tools)
if(SL_FUZZ)  # libFuzzer targets of the loaders (scripts/fuzz.sh)
  add_subdirectory(fuzz)
endif()
