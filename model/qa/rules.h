// The fixed numbers and names of SpatialLiDAR-QA (docs/qa_rules.md sections 1-5).
// Every constant here is part of the rules themselves: a record generated with other values
// breaks them.
#pragma once

#include <array>

namespace model {

// Section 1: eligibility.
constexpr int kQaMinPoints = 5;      // num_lidar_pts >= 5 [paper]
constexpr double kQaRange = 54.0;    // |x|, |y| <= 54 m: the perceptual square = bin range [ours]
// Section 2: coordinate bins.
constexpr double kQaBin = 0.25;      // 433 values per axis over [-54, 54]
// Section 4: single-step pairs.
constexpr double kQaPairMin = 3.0;        // 3 <= |d| [paper]
constexpr double kQaPairMax = 20.0;       // |d| <= 20 [paper]
constexpr double kQaAmbiguityGap = 2.0;   // dist_2nd - dist_1st < 2 m -> ambiguous [paper]
constexpr double kQaCrowdRadius = 2.0;    // another centre within 2 m of t -> crowded [ours]
// Section 5: task-specific margins.
constexpr double kQaLocMargin = 1.0;        // localization: 2nd nearest of the class >= 1 m farther [ours]
constexpr double kQaIsolationRadius = 3.0;  // object identification: nothing within 3 m [ours]
// Tolerance of the checker's slab (segment parameter) and SAT (metres) tests.
constexpr double kQaEps = 1e-6;

// Section 3: the four direction relations in the fixed sensor axes (+x right, +y forward).
enum class QaRelation { front, back, left, right };
constexpr int kNumRelations = 4;
constexpr std::array<QaRelation, kNumRelations> kRelations = {QaRelation::front, QaRelation::back,
                                                              QaRelation::left, QaRelation::right};

inline const char* relation_name(QaRelation r) {
  constexpr const char* names[] = {"front", "back", "left", "right"};
  return names[static_cast<int>(r)];
}
// Words used in questions: "in front of", "behind", "to the left of", "to the right of".
inline const char* relation_text(QaRelation r) {
  constexpr const char* text[] = {"in front of", "behind", "to the left of", "to the right of"};
  return text[static_cast<int>(r)];
}
inline QaRelation opposite(QaRelation r) {
  constexpr QaRelation opp[] = {QaRelation::back, QaRelation::front, QaRelation::right, QaRelation::left};
  return opp[static_cast<int>(r)];
}

// Section 5: maneuvers and their corridors (sensor frame, lane width 3.5 m) [ours].
enum class QaManeuver { straight, left, right };
constexpr int kNumManeuvers = 3;

struct Corridor {
  double xmin, xmax, ymin, ymax;
};
inline Corridor corridor(QaManeuver m) {
  constexpr Corridor c[] = {{-1.75, 1.75, 0.0, 20.0}, {-5.25, -1.75, -10.0, 15.0}, {1.75, 5.25, -10.0, 15.0}};
  return c[static_cast<int>(m)];
}
inline const char* maneuver_name(QaManeuver m) {
  constexpr const char* names[] = {"straight", "left", "right"};
  return names[static_cast<int>(m)];
}
inline const char* maneuver_question(QaManeuver m) {
  constexpr const char* q[] = {"Can the ego vehicle continue straight?",
                               "Can the ego vehicle change lanes to the left?",
                               "Can the ego vehicle change lanes to the right?"};
  return q[static_cast<int>(m)];
}

}  // namespace model
