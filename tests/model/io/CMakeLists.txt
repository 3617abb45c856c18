# Loader tests: each builds its small dataset in a temporary folder.
sl_add_test(NAME test_io
  SOURCES fixture.cpp test_nuscenes_loader.cpp test_kitti_loader.cpp test_pcd_loader.cpp test_dataset_cache.cpp
  LIBS sl_model nlohmann_json::nlohmann_json
  LABELS io)
