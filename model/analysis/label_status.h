// The review status an annotator gives a QA record, shared by the
// annotation store (app/studio/annotation) and the triage filter (model/analysis).
#pragma once

#include <optional>
#include <string>

namespace model {

enum class LabelStatus { unreviewed, verified, wrong, ambiguous };
constexpr int kNumLabelStatuses = 4;

// "unreviewed" | "verified" | "wrong" | "ambiguous"
const char* label_status_name(LabelStatus s);
std::optional<LabelStatus> label_status_from_name(const std::string& name);

}  // namespace model
