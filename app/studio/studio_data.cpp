#include "app/studio/studio_data.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <sys/stat.h>

#include "viz/bev_layers.h"

namespace app {

void StudioData::reindex() {
  index = model::RecordIndex(dataset ? &dataset->keyframes : nullptr, &records);
}

void open_dataroot(StudioData& d, const std::string& dataroot, const std::string& version) {
  model::LoadOptions opt;
  opt.dataroot = dataroot;
  opt.version = version;
  bool cached = false;
  model::Dataset ds = model::load_dataset_cached(opt, d.cache_dir, &cached);
  d.dataset = std::move(ds);
  d.reindex();
  d.dataset_from_cache = cached;
  d.dataroot = dataroot;
  d.version = version;
  d.scene = model::Scene{};
  d.scene_token.clear();
  d.scene_error.clear();
  d.mismatch = dataroot_mismatch(d);
}

void open_qa(StudioData& d, const model::QaFile& file) {
  d.records = file.records;
  d.reindex();
  d.qa_path = file.path;
  d.mismatch = dataroot_mismatch(d);
}

namespace {

// The shared colour scale of a_i: [lo, hi] over every trace, never empty.
viz::ScalarRange a_range_of(const std::optional<std::pair<float, float>>& lo_hi) {
  viz::ScalarRange r{0, 1};
  if (lo_hi) r = {lo_hi->first, lo_hi->second};
  if (r.hi <= r.lo) r.hi = r.lo + 1e-3f;
  return r;
}

}  // namespace

TraceSet traces_from(std::vector<model::Trace> traces, const std::string& label) {
  TraceSet set;
  set.path = label;
  set.traces_ = std::move(traces);
  std::optional<std::pair<float, float>> lo_hi;
  for (size_t i = 0; i < set.traces_.size(); ++i) {
    set.by_qa_id_[set.traces_[i].qa_id] = i;
    for (float a : set.traces_[i].token_a) {
      if (!lo_hi) lo_hi = std::make_pair(a, a);
      lo_hi->first = std::min(lo_hi->first, a);
      lo_hi->second = std::max(lo_hi->second, a);
    }
  }
  set.a_range = a_range_of(lo_hi);
  return set;
}

void open_traces(TraceSet& set, const std::string& path, const std::string& cache_dir) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
    set = traces_from(model::read_traces_jsonl(path), path);
    return;
  }
  auto index = std::make_shared<model::TraceIndex>(model::TraceIndex::open(path, cache_dir));
  TraceSet fresh;
  fresh.path = path;
  for (size_t i = 0; i < index->size(); ++i) fresh.by_qa_id_[index->summary(i).qa_id] = i;
  fresh.a_range = a_range_of(index->a_range());
  fresh.index_ = std::move(index);
  set = std::move(fresh);
}

const model::Trace* TraceSet::summary(const std::string& qa_id) const {
  auto it = by_qa_id_.find(qa_id);
  if (it == by_qa_id_.end()) return nullptr;
  return index_ ? &index_->summary(it->second) : &traces_[it->second];
}

const model::Trace* TraceSet::find(const std::string& qa_id) const {
  auto it = by_qa_id_.find(qa_id);
  if (it == by_qa_id_.end()) return nullptr;
  if (!index_) return &traces_[it->second];
  const size_t i = it->second;
  for (auto l = loaded_.begin(); l != loaded_.end(); ++l)
    if (l->first == i) {
      loaded_.splice(loaded_.begin(), loaded_, l);  // nodes stay put: pointers handed out stay valid
      return &loaded_.front().second;
    }
  if (failed_.count(i)) return nullptr;
  try {
    loaded_.emplace_front(i, index_->load(i));
  } catch (const std::exception& e) {
    failed_[i] = e.what();
    return nullptr;
  }
  if (loaded_.size() > kLoaded) loaded_.pop_back();
  return &loaded_.front().second;
}

std::string TraceSet::load_error(const std::string& qa_id) const {
  auto it = by_qa_id_.find(qa_id);
  if (it == by_qa_id_.end()) return "";
  auto f = failed_.find(it->second);
  return f == failed_.end() ? "" : f->second;
}

std::string dataroot_mismatch(const StudioData& d) {
  if (!d.dataset || d.records.empty()) return "";
  size_t matched = 0;
  std::map<std::string, int> splits, datasets;  // of the records without a keyframe here
  for (const auto& r : d.records) {
    if (d.index.scene_of(r)) {
      ++matched;
    } else {
      ++splits[r.split.empty() ? "(none)" : r.split];
      ++datasets[r.dataset.empty() ? "(none)" : r.dataset];
    }
  }
  if (matched == d.records.size()) return "";
  auto most = [](const std::map<std::string, int>& m) {
    std::string best;
    int n = -1;
    for (const auto& [k, c] : m)
      if (c > n) best = k, n = c;
    return best + (m.size() > 1 ? " and " + std::to_string(m.size() - 1) + " more" : "");
  };
  return std::to_string(matched) + " of " + std::to_string(d.records.size()) + " records match this dataroot (" +
         d.dataroot + ", " + std::to_string(d.dataset->keyframes.size()) + " keyframes); " +
         (matched ? "the others are" : "they are") + " from split " +
         most(splits) + " (dataset " + most(datasets) + ")";
}

const model::Scene* find_keyframe(const StudioData& d, const std::string& sample_token) {
  return d.index.scene(sample_token);
}

void ensure_scene(StudioData& d, const std::string& sample_token) {
  if (d.scene_token == sample_token && !sample_token.empty()) return;
  d.scene_token = sample_token;
  d.scene_error.clear();
  const model::Scene* kf = find_keyframe(d, sample_token);
  if (!kf) {
    d.scene = model::Scene{};
    d.scene.sample_token = sample_token;
    if (d.dataset) d.scene_error = "keyframe " + sample_token + " is not in " + d.dataroot;
    return;
  }
  d.scene = *kf;
  try {
    model::load_points(d.scene);
    if (d.aggregated_sweeps > 1) aggregate_sweeps(d.scene, d.aggregated_sweeps);
    d.height_range = viz::scan_range(d.scene.points, viz::PointColoring::height);
    d.intensity_range = viz::scan_range(d.scene.points, viz::PointColoring::intensity);
  } catch (const std::exception& e) {
    d.scene.points.clear();
    d.scene_error = e.what();
  }
}

void aggregate_sweeps(model::Scene& scene, int k) {
  const size_t n = scene.points.size();
  scene.points.reserve(n * static_cast<size_t>(k));
  for (int s = 1; s < k; ++s) {
    const double a = 0.002 * s, c = std::cos(a), sn = std::sin(a);
    for (size_t i = 0; i < n; ++i) {
      model::LidarPoint p = scene.points[i];
      const double x = p.x, y = p.y;
      p.x = static_cast<float>(c * x - sn * y);
      p.y = static_cast<float>(sn * x + c * y);
      scene.points.push_back(p);
    }
  }
}

}  // namespace app
