// The eight SpatialLiDAR-QA object classes and how dataset categories map onto them.
// Mapping follows docs/qa_rules.md section 1 (nuScenes detection mapping; KITTI types).
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace model {

enum class ObjectClass : signed char {
  none = -1,  // a category the QA ignores (barrier, animal, ...)
  car = 0,
  truck,
  bus,
  trailer,
  construction_vehicle,
  pedestrian,
  bicycle,
  motorcycle,
};

constexpr int kNumClasses = 8;

// Class names exactly as written in questions and answers (underscore kept).
constexpr std::array<std::string_view, kNumClasses> kClassNames = {
    "car", "truck", "bus", "trailer", "construction_vehicle", "pedestrian", "bicycle", "motorcycle"};

// "car" for ObjectClass::car; "none" for ObjectClass::none.
std::string_view class_name(ObjectClass c);
// Inverse of class_name for the eight classes; nullopt for anything else.
std::optional<ObjectClass> class_from_name(std::string_view name);
// nuScenes category name ("vehicle.bus.rigid") -> class, none when unmapped.
ObjectClass class_from_nuscenes_category(std::string_view category);
// KITTI label type ("Car", "Van", "Cyclist") -> class, none when unmapped.
ObjectClass class_from_kitti_type(std::string_view type);

inline int class_index(ObjectClass c) { return static_cast<int>(c); }

}  // namespace model
