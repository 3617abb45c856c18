// What the studio has open: the dataroot's keyframes, the QA records (the trace sets are per
// comparison side, app_state.h), and the scan of the selected keyframe (loaded on demand, one at a time).
#pragma once

#include <list>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "app/studio/point_colouring.h"
#include "model/dataset.h"
#include "model/qa_record.h"
#include "model/record_index.h"
#include "model/trace.h"
#include "model/trace_index.h"

namespace app {

// One side's traces. Opened from a file, it holds each trace's summary (model::TraceIndex: no
// per-token arrays) for the triage table and reads a complete trace from the file when a record
// is drawn, keeping the last few; made from traces in memory (a live run, a test), it holds them.
class TraceSet {
 public:
  std::string path;                // "" when none is open
  viz::ScalarRange a_range{0, 1};  // a_i over every trace of the file (the shared colour scale)

  size_t size() const { return by_qa_id_.size(); }
  bool empty() const { return by_qa_id_.empty(); }
  // Metrics and failure analysis need only this (file-backed: token_c, token_a, beta empty).
  const model::Trace* summary(const std::string& qa_id) const;
  // The complete trace, read on demand; null when there is none or it cannot be read (then
  // load_error(qa_id) says why, and it is not retried).
  const model::Trace* find(const std::string& qa_id) const;
  std::string load_error(const std::string& qa_id) const;
  bool from_cache() const { return index_ && index_->from_cache(); }

  friend TraceSet traces_from(std::vector<model::Trace> traces, const std::string& label);
  friend void open_traces(TraceSet& set, const std::string& path, const std::string& cache_dir);

 private:
  static constexpr size_t kLoaded = 8;  // complete traces kept (both sides draw one each per frame)
  std::vector<model::Trace> traces_;    // complete, when made in memory
  std::shared_ptr<const model::TraceIndex> index_;  // file-backed: summaries and line offsets
  std::unordered_map<std::string, size_t> by_qa_id_;
  mutable std::list<std::pair<size_t, model::Trace>> loaded_;  // most recently drawn first
  mutable std::unordered_map<size_t, std::string> failed_;
};

struct StudioData {
  StudioData() = default;
  StudioData(const StudioData&) = delete;  // `index` refers to this object's vectors
  StudioData& operator=(const StudioData&) = delete;

  // Rebuilds `index` over the keyframes and records held now; open_dataroot and open_qa call it.
  void reindex();

  std::string cache_dir;  // the user's cache folder (model/user_cache.h); "" = --no-cache
  std::string dataroot, version;
  std::optional<model::Dataset> dataset;
  bool dataset_from_cache = false;  // the tables came from the cache folder's entry

  std::string qa_path;
  std::vector<model::QaRecord> records;  // as read from the file (the source is never modified)
  model::RecordIndex index;  // record -> keyframe, target box; by id and by sample token
  std::string mismatch;  // dataroot_mismatch() of the open pair, kept current by open_dataroot / open_qa

  // The keyframe of the selected record with its points (empty scene when unknown).
  model::Scene scene;
  std::string scene_token;   // sample token whose points `scene` holds; "" = none
  std::string scene_error;   // why the scan could not be loaded, shown in the UI
  viz::ScalarRange height_range, intensity_range;  // per-sample colour ranges of `scene`
  int aggregated_sweeps = 1; // > 1: the benchmark's aggregated copies of the scan
};

// Each open_* throws std::runtime_error / model::DataError naming the file and what is wrong;
// the previous contents stay when it throws.
void open_dataroot(StudioData& d, const std::string& dataroot, const std::string& version = "");
// The records of a QA file read once (model::read_qa_file); the label store opens the same read.
void open_qa(StudioData& d, const model::QaFile& file);
// A regular file is indexed (its summaries cached in `cache_dir`, "" = no cache); anything else
// (a FIFO) is read whole.
void open_traces(TraceSet& set, const std::string& path, const std::string& cache_dir);
TraceSet traces_from(std::vector<model::Trace> traces, const std::string& label);

// "" when a dataroot and a QA file are open and every record's keyframe is in the dataroot;
// else one line for a banner: "0 of 65 records match this dataroot (/d, 8000 keyframes); the
// QA is from split mini_train (dataset nuscenes)". Empty too while either is missing.
std::string dataroot_mismatch(const StudioData& d);

// Keyframe of `sample_token`, or null when no dataroot holds it.
const model::Scene* find_keyframe(const StudioData& d, const std::string& sample_token);
// Makes d.scene the keyframe of `sample_token` with its points (no-op when already loaded).
// Failures go to d.scene_error; the scene keeps the token so it is not retried every frame.
void ensure_scene(StudioData& d, const std::string& sample_token);
// Appends (k-1) copies of the scan, each rotated by a small angle, to mimic k aggregated
// sweeps of the same street for the frame-time benchmark.
void aggregate_sweeps(model::Scene& scene, int k);

}  // namespace app
