// Cross-record and cross-file checks of a traces file (model/analysis/trace_checks.h).
#include "model/analysis/trace_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "model/dataset.h"
#include "model/record_index.h"

namespace model {

namespace {

struct Extent {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool inside(const Vec2f& p, double margin) const {
    return p[0] >= x0 - margin && p[0] <= x1 + margin && p[1] >= y0 - margin && p[1] <= y1 + margin;
  }
  std::string text(double margin) const {
    char b[160];
    std::snprintf(b, sizeof b, "inside the scan's extent x [%.1f, %.1f], y [%.1f, %.1f] (+%.0f m)", x0, x1, y0, y1,
                  margin);
    return b;
  }
};

std::string xy_text(const Vec2f& p) {
  char b[64];
  std::snprintf(b, sizeof b, "got [%.2f, %.2f]", p[0], p[1]);
  return b;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

void check_softmaxes(const Trace& t, const std::string& where, std::vector<TraceProblem>& out) {
  if (!t.proposals.empty()) {
    double sum = 0;
    float best = -INFINITY;
    for (const auto& p : t.proposals) {
      sum += p.alpha;
      best = std::max(best, p.s);
    }
    if (std::abs(sum - 1) > kSoftmaxSumTolerance)
      out.push_back({where, "proposals.alpha", "a softmax over the proposals (summing to 1), sums to " + fmt(sum)});
    if (t.j_star >= 0 && t.proposals[t.j_star].s != best)
      out.push_back({where, "j_star", "an argmax of s (s = " + fmt(best) + "), proposal " + std::to_string(t.j_star) +
                                          " has s = " + fmt(t.proposals[t.j_star].s)});
  }
  if (!t.beta.empty()) {
    double sum = 0;
    for (float b : t.beta) sum += b;
    if (std::abs(sum - 1) > kSoftmaxSumTolerance)
      out.push_back({where, "beta.beta", "a softmax over N_ref (summing to 1), sums to " + fmt(sum)});
  }
}

void check_extent(const Trace& t, const Extent& e, const std::string& where, std::vector<TraceProblem>& out) {
  for (size_t i = 0; i < t.token_c.size(); ++i)
    if (!e.inside(t.token_c[i], kTokenExtentMargin)) {
      out.push_back({where, "tokens.c[" + std::to_string(i) + "]", e.text(kTokenExtentMargin) + ", " + xy_text(t.token_c[i])});
      break;  // one is enough: the tokens are of another scan or another frame
    }
  auto point = [&](const char* field, const std::optional<Vec2f>& p) {
    if (p && !e.inside(*p, kPredictionExtentMargin))
      out.push_back({where, field, e.text(kPredictionExtentMargin) + ", " + xy_text(*p)});
  };
  point("pred_xy", t.pred_xy);
  point("p_coarse", t.p_coarse);
}

}  // namespace

std::vector<TraceProblem> check_trace_set(const std::vector<Trace>& traces, const std::vector<int>& lines,
                                          const std::string& path, const std::vector<QaRecord>* records,
                                          std::vector<Scene>* scenes) {
  std::vector<TraceProblem> out;
  const RecordIndex index(scenes, records);
  std::map<std::string, std::optional<Extent>> extents;  // scans read once; nullopt: unreadable
  std::map<std::string, int> first_line;
  for (size_t k = 0; k < traces.size(); ++k) {
    const Trace& t = traces[k];
    const std::string where = path + ":" + std::to_string(lines[k]);
    if (auto [it, fresh] = first_line.emplace(t.qa_id, lines[k]); !fresh)
      out.push_back({where, "qa_id", "one trace per question, '" + t.qa_id + "' also at line " + std::to_string(it->second)});
    check_softmaxes(t, where, out);
    std::string token = t.sample_token;
    if (records) {
      const QaRecord* rec = index.record(t.qa_id);
      if (!rec) {
        out.push_back({where, "qa_id", "the id of a record of the QA file, no record '" + t.qa_id + "'"});
        continue;
      }
      const QaRecord& r = *rec;
      if (!t.sample_token.empty() && t.sample_token != r.sample_token)
        out.push_back({where, "sample_token", "the QA record's sample_token '" + r.sample_token + "', got '" +
                                                  t.sample_token + "'"});
      token = r.sample_token;
    }
    if (!scenes || token.empty()) continue;
    const std::optional<size_t> sc = index.scene_index(token);
    if (!sc) {
      out.push_back({where, "sample_token", "a keyframe of the dataroot, no keyframe '" + token + "'"});
      continue;
    }
    auto ex = extents.find(token);
    if (ex == extents.end()) {
      Scene& s = (*scenes)[*sc];
      std::optional<Extent> e;
      try {
        load_points(s);
        if (!s.points.empty()) {
          Extent v{s.points[0].x, s.points[0].x, s.points[0].y, s.points[0].y};
          for (const auto& p : s.points) {
            v.x0 = std::min<double>(v.x0, p.x), v.x1 = std::max<double>(v.x1, p.x);
            v.y0 = std::min<double>(v.y0, p.y), v.y1 = std::max<double>(v.y1, p.y);
          }
          e = v;
        }
      } catch (const std::exception& err) {
        out.push_back({where, "sample_token", std::string("a readable scan (") + err.what() + ")"});
      }
      s.points.clear();
      s.points.shrink_to_fit();
      ex = extents.emplace(token, e).first;
    }
    if (ex->second) check_extent(t, *ex->second, where, out);
  }
  return out;
}

}  // namespace model
