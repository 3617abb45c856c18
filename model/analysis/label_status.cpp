#include "model/analysis/label_status.h"

namespace model {

namespace {
constexpr const char* kNames[kNumLabelStatuses] = {"unreviewed", "verified", "wrong", "ambiguous", "corrected"};
}  // namespace

const char* label_status_name(LabelStatus s) { return kNames[static_cast<int>(s)]; }

std::optional<LabelStatus> label_status_from_name(const std::string& name) {
  for (int i = 0; i < kNumLabelStatuses; ++i)
    if (name == kNames[i]) return static_cast<LabelStatus>(i);
  return std::nullopt;
}

LabelStatus exported_status(LabelStatus s, bool edited) {
  if (s == LabelStatus::wrong || s == LabelStatus::ambiguous) return s;
  return edited ? LabelStatus::corrected : s;
}

}  // namespace model
