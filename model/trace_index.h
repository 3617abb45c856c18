// A trace file opened for random access, so that a viewer of a val-sized run (19k questions,
// hundreds of MB of traces) holds only what its table needs and reads a complete trace when it
// draws one. Opening reads the file once, keeps each question's summary and where its lines
// are, and stores that in the user's cache folder (model/user_cache.h); opening the same
// unchanged file again reads only the cache entry.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/trace.h"
#include "model/user_cache.h"

namespace model {

class TraceIndex {
 public:
  // `path` must be a regular file (lines are read again by offset). `cache_dir` "" caches nothing.
  // Throws std::runtime_error with the file's first problem, as read_traces_jsonl does.
  static TraceIndex open(const std::string& path, const std::string& cache_dir);

  const std::string& path() const { return path_; }
  size_t size() const { return summaries_.size(); }
  // Trace i (file order) with every field except the per-token arrays token_c, token_a,
  // beta_index and beta, which are empty: what metrics and failure analysis read.
  const Trace& summary(size_t i) const { return summaries_.at(i); }
  // The complete trace i, read from its two lines. Throws std::runtime_error naming the file when
  // it changed (size or mtime) since it was opened, or its lines no longer parse.
  Trace load(size_t i) const;
  // min and max a_i over every trace of the file; nullopt when no trace has a_i.
  const std::optional<std::pair<float, float>>& a_range() const { return a_range_; }

  // Whether open() took the summaries from the cache, and why an entry could not be written ("").
  bool from_cache() const { return from_cache_; }
  const std::string& cache_note() const { return cache_note_; }
  // The entry that caches `path` in `cache_dir` (for tests and for the user who wants it gone).
  static std::string cache_entry(const std::string& cache_dir, const std::string& path);

 private:
  bool read_cache(const std::string& entry);
  std::string cache_body() const;

  std::string path_;
  FileStamp stamp_;
  std::vector<Trace> summaries_;
  std::vector<TraceLineRef> question_, block_;
  std::optional<std::pair<float, float>> a_range_;
  bool from_cache_ = false;
  std::string cache_note_;
};

// The summary of a trace: `t` without token_c, token_a, beta_index and beta.
Trace trace_summary(Trace t);

}  // namespace model
