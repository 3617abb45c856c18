# Project-wide CMake helpers: warnings per target and one way to add a test.

function(sl_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
endfunction()

# sl_add_test(NAME name SOURCES a.cpp ... LIBS lib ... [LABELS l ...])
# Builds a GoogleTest executable and registers every test in it with CTest.
function(sl_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # test_support/
  target_compile_definitions(${T_NAME} PRIVATE SL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  sl_warnings(${T_NAME})
  # A cache folder in the build tree: tests never read or write the user's (model/user_cache.h).
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${T_LABELS}"
               ENVIRONMENT "SL_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
               ENVIRONMENT_MODIFICATION "XDG_CACHE_HOME=set:${CMAKE_BINARY_DIR}/test_cache")
endfunction()

# Heavy dependencies (libtorch, PCL, VTK) live in run-time modules that a program dlopens
# only when a command needs them (model/io/module_loader.h), so `spatiallidar render`
# starts without them. Modules are written next to the `spatiallidar` binary in the build
# tree and installed to <libdir>/spatiallidar; the loader looks there relative to
# /proc/self/exe. Static libraries a module links are compiled -fPIC by sl_add_module, and
# their symbols stay inside the module (hidden visibility, --exclude-libs): the only entry
# points are the extern "C" functions marked SL_MODULE_EXPORT.
set(SL_MODULE_BUILD_DIR ${CMAKE_BINARY_DIR}/app/cli)
set(SL_MODULE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/spatiallidar)

# Turns on POSITION_INDEPENDENT_CODE for the project's static libraries in `libs` and in
# what they link, so they can go into a module.
function(sl_make_pic libs)
  foreach(lib IN LISTS libs)
    if(NOT TARGET ${lib})
      continue()
    endif()
    get_target_property(type ${lib} TYPE)
    get_target_property(imported ${lib} IMPORTED)
    if(imported OR NOT type STREQUAL "STATIC_LIBRARY")
      continue()
    endif()
    get_target_property(pic ${lib} POSITION_INDEPENDENT_CODE)
    if(pic)
      continue()
    endif()
    set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    get_target_property(deps ${lib} LINK_LIBRARIES)
    if(deps)
      sl_make_pic("${deps}")
    endif()
  endforeach()
endfunction()

# sl_add_module(target FILE libname.so SOURCES a.cpp ... LIBS lib ...)
function(sl_add_module target)
  cmake_parse_arguments(M "" "FILE" "SOURCES;LIBS" ${ARGN})
  add_library(${target} MODULE ${M_SOURCES})
  string(REGEX REPLACE "\\.so$" "" name "${M_FILE}")
  set_target_properties(${target} PROPERTIES
    PREFIX "" OUTPUT_NAME ${name} SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY ${SL_MODULE_BUILD_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(${target} PRIVATE ${M_LIBS})
  sl_make_pic("${M_LIBS}")
  target_link_options(${target} PRIVATE -Wl,--exclude-libs,ALL -Wl,--as-needed)
  # Every symbol resolved at link time, not at dlopen: except under sanitizers, whose
  # runtime clang links into the program only.
  if(NOT SL_SANITIZE AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  endif()
  sl_warnings(${target})
  install(TARGETS ${target} LIBRARY DESTINATION ${SL_MODULE_INSTALL_DIR})
endfunction()
