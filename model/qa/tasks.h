// The five tasks of docs/qa_rules.md section 5: which items of a keyframe qualify, and the record
// each one becomes, with the exact question and answer templates.
#pragma once

#include <vector>

#include "model/qa/pair_rule.h"
#include "model/qa/stats.h"
#include "model/qa_record.h"

namespace model {

// Localization: per class present, its nearest instance to the origin; the class is kept
// when the 2nd nearest is >= 1 m farther. Returns object indices in class order.
std::vector<int> localization_targets(const EligibleSet& e, QaFilterCounts* counts = nullptr);
// Object identification: objects with no other eligible centre within 3 m.
std::vector<int> identification_targets(const EligibleSet& e, const PairTable& tab,
                                        QaFilterCounts* counts = nullptr);
// Maneuver: feasible iff no eligible footprint intersects or touches the corridor.
bool maneuver_feasible(const EligibleSet& e, QaManeuver m);
bool maneuver_feasible(const Scene& scene, QaManeuver m);  // same, straight from the boxes

// Records. `k` numbers the records of one (keyframe, task): id "<sample_token>/<task>/<k>".
QaRecord make_localization(const Scene& s, const EligibleSet& e, int t, int k);
QaRecord make_identification(const Scene& s, const EligibleSet& e, int o, int k);
QaRecord make_single_step(const Scene& s, const EligibleSet& e, int r, QaRelation d, int t, int k);
QaRecord make_multi_step(const Scene& s, const EligibleSet& e, const Chain& c, int k);
QaRecord make_maneuver(const Scene& s, QaManeuver m, bool feasible, int k);

// Question texts, shared with the record checker.
std::string localization_question(ObjectClass c);
std::string identification_question(double x, double y);
std::string single_step_question(QaRelation d, ObjectClass ref, double rx, double ry);
std::string multi_step_question(QaRelation d1, QaRelation d2, ObjectClass ref, double rx, double ry);

}  // namespace model
