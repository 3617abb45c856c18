// The review status an annotator gives a QA record, shared by the
// annotation store (app/studio/annotation) and the triage filter (model/analysis).
#pragma once

#include <optional>
#include <string>

namespace model {

// corrected: the annotator changed the record (target, class, question, maneuver label); an
// exported corrected record keeps its original values beside it ("label_original").
enum class LabelStatus { unreviewed, verified, wrong, ambiguous, corrected };
constexpr int kNumLabelStatuses = 5;

// "unreviewed" | "verified" | "wrong" | "ambiguous" | "corrected"
const char* label_status_name(LabelStatus s);
std::optional<LabelStatus> label_status_from_name(const std::string& name);

// The status a record carries out of the studio: `corrected` once its content differs from
// the source (`edited`), unless the annotator called it wrong or ambiguous, which says more.
LabelStatus exported_status(LabelStatus s, bool edited);

}  // namespace model
