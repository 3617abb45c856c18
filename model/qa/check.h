// Re-checks one QA record against the docs/qa_rules.md rules on its scene, each rule the
// record breaks in words: the studio's annotation re-check.
#pragma once

#include <string>
#include <vector>

#include "model/qa_record.h"
#include "model/scene.h"

namespace model {

// Each rule the record breaks, in words ("target is not the nearest car"); empty when the
// record is valid. Dataset-wide rules (maneuver balance, duplicate ids) are not judged here.
std::vector<std::string> check_qa_record(const Scene& scene, const QaRecord& record);

}  // namespace model
