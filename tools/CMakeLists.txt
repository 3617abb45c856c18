# Developer tools that read the network (not part of the CLI).
if(TARGET sl_net)
  find_package(Torch REQUIRED)
  add_executable(sl_seg_confusion seg_confusion.cpp)
  target_link_libraries(sl_seg_confusion PRIVATE sl_net sl_model ${TORCH_LIBRARIES})
  sl_warnings(sl_seg_confusion)
endif()
