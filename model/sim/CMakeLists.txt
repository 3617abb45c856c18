# model/sim: procedural scenes, the ray-cast LIDAR_TOP model and the nuScenes-layout writer.
target_sources(sl_model PRIVATE
  sim_catalog.cpp
  sim_world.cpp
  sim_background.cpp
  sim_traffic.cpp
  sim_people.cpp
  sim_overlap.cpp
  sim_lidar.cpp
  sim_frame.cpp
  sim_writer.cpp
  simulator.cpp)
