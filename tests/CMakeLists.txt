# tests/ mirrors the source folders; each part registers its own GoogleTest binaries.
foreach(part model/core model/io model/sim model/qa model/net model/analysis viz app app/cli python robustness)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    if(part STREQUAL "model/net" AND NOT SL_WITH_TORCH)
      continue()
    endif()
    add_subdirectory(${part})
  endif()
endforeach()
