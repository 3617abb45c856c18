#include "app/studio/point_colouring.h"

namespace app {

viz::ScalarRange shared_range(viz::PointColoring mode) {
  switch (mode) {
    case viz::PointColoring::height: return {-2.5f, 3.0f};  // metres: the road to a truck's roof
    case viz::PointColoring::intensity: return {0.f, 100.f};
    default: return {0.f, 1.f};
  }
}

}  // namespace app
