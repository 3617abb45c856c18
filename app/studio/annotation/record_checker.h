// The docs/qa_rules.md re-check the studio runs after an edit, behind a function type so the store and
// its tests do not depend on the QA generator (tests pass a fake).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "model/qa_record.h"
#include "model/scene.h"

namespace app {

// Each rule the record breaks on its scene, in words; empty when it passes.
using RecordChecker = std::function<std::vector<std::string>(const model::Scene&, const model::QaRecord&)>;

// model::check_qa_record of model/qa: the rules of docs/qa_rules.md.
RecordChecker spec_qa_checker();

}  // namespace app
