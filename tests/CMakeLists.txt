# tests/ mirrors the source folders; each part registers its own GoogleTest binaries.
foreach(part model/core model/io model/sim model/qa model/net model/analysis viz app app/cli python robustness)
  if(part STREQUAL "model/net" AND NOT SL_WITH_TORCH)
    continue()
  endif()
  add_subdirectory(${part})
endforeach()
