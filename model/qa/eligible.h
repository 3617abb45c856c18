// The eligible objects of a keyframe (docs/qa_rules.md section 1): mapped class, >= 5 LiDAR points,
// centre inside the +-54 m square. Every rule sees only these; the others are neither
// candidates nor obstacles.
#pragma once

#include <string>
#include <vector>

#include "model/qa/geometry.h"
#include "model/scene.h"

namespace model {

bool is_eligible(const Box& b);

// What eligibility rejected, per box (summed into QaFilterCounts).
struct BoxCounts {
  long boxes = 0;
  long unmapped_class = 0;  // category the QA ignores
  long too_few_points = 0;  // mapped, num_lidar_pts < 5
  long out_of_range = 0;    // mapped, enough points, centre outside |x|, |y| <= 54
  long eligible = 0;
};

// Eligible objects in a canonical order (hash of the annotation token, the token, then the
// position in the scene) so that draws do not depend on the order of the annotation table. Index i is "object i".
struct EligibleSet {
  std::vector<int> box;  // index into scene.boxes
  std::vector<double> x, y;
  std::vector<Footprint> footprint;
  std::vector<ObjectClass> cls;
  // The same objects sorted by y (ties by index), so rules with a distance limit only visit
  // a window of them: by_y[j] is an object index, y_sorted[j] its y.
  std::vector<int> by_y;
  std::vector<double> y_sorted, x_by_y, radius_by_y;
  double max_radius = 0;  // largest footprint half diagonal
  int size() const { return static_cast<int>(box.size()); }
};

EligibleSet eligible_objects(const Scene& scene, BoxCounts* counts = nullptr);

}  // namespace model
