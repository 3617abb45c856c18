#include "model/trace_index.h"

#include <algorithm>
#include <stdexcept>

#include "model/input_file.h"

namespace model {

namespace {

// Bump the digit when the entry's layout or the Trace fields it holds change.
const std::string kMagic = "SLTRIDX2";  // 2: PrlParams::seed_objectness

void put_xy(CacheWriter& w, const Vec2f& v) {
  w.f32(v[0]);
  w.f32(v[1]);
}
Vec2f get_xy(CacheReader& r) {
  Vec2f v;
  v[0] = r.f32();
  v[1] = r.f32();
  return v;
}
void put_opt_xy(CacheWriter& w, const std::optional<Vec2f>& v) {
  w.boolean(v.has_value());
  if (v) put_xy(w, *v);
}
std::optional<Vec2f> get_opt_xy(CacheReader& r) {
  if (!r.boolean()) return std::nullopt;
  return get_xy(r);
}
void put_ref(CacheWriter& w, const TraceLineRef& ref) {
  w.u64(ref.offset);
  w.u64(ref.length);
  w.i32(ref.line);
}
TraceLineRef get_ref(CacheReader& r) {
  TraceLineRef ref;
  ref.offset = r.u64();
  ref.length = r.u64();
  ref.line = r.i32();
  return ref;
}

void put_summary(CacheWriter& w, const Trace& t) {
  w.str(t.qa_id);
  w.str(t.model);
  w.str(t.variant);
  w.str(t.answer_text);
  w.boolean(t.pred_class.has_value());
  if (t.pred_class) w.str(*t.pred_class);
  put_opt_xy(w, t.pred_xy);
  w.u64(t.proposals.size());
  for (const TraceProposal& p : t.proposals) {
    put_xy(w, p.o);
    put_xy(w, p.p);
    w.f32(p.s);
    w.f32(p.alpha);
    w.i32(p.members);
  }
  w.i32(t.j_star);
  put_opt_xy(w, t.p_coarse);
  w.boolean(t.fallback);
  w.f64(t.encoder_ms);
  w.f64(t.lm_ms);
  w.f64(t.prl_ms);
  w.str(t.sample_token);
  w.boolean(t.prl.has_value());
  if (t.prl) {
    w.f32(t.prl->r_agg);
    w.f32(t.prl->r_nms);
    w.i32(t.prl->M);
    w.f32(t.prl->seed_min_fg);
    w.boolean(t.prl->seed_objectness);
  }
  w.u64(t.hops.size());
  for (const TraceHop& h : t.hops) {
    w.str(h.role);
    w.u64(h.top_index.size());
    for (size_t k = 0; k < h.top_index.size(); ++k) {
      w.i32(h.top_index[k]);
      w.f32(h.top_alpha.at(k));
    }
    w.i32(h.j_star);
    put_opt_xy(w, h.p_hat);
  }
  put_opt_xy(w, t.offset);
}

Trace get_summary(CacheReader& r) {
  Trace t;
  t.qa_id = r.str();
  t.model = r.str();
  t.variant = r.str();
  t.answer_text = r.str();
  if (r.boolean()) t.pred_class = r.str();
  t.pred_xy = get_opt_xy(r);
  t.proposals.resize(r.count(28));
  for (TraceProposal& p : t.proposals) {
    p.o = get_xy(r);
    p.p = get_xy(r);
    p.s = r.f32();
    p.alpha = r.f32();
    p.members = r.i32();
  }
  t.j_star = r.i32();
  t.p_coarse = get_opt_xy(r);
  t.fallback = r.boolean();
  t.encoder_ms = r.f64();
  t.lm_ms = r.f64();
  t.prl_ms = r.f64();
  t.sample_token = r.str();
  if (r.boolean()) {
    PrlParams p;
    p.r_agg = r.f32();
    p.r_nms = r.f32();
    p.M = r.i32();
    p.seed_min_fg = r.f32();
    p.seed_objectness = r.boolean();
    t.prl = p;
  }
  t.hops.resize(r.count(21));
  for (TraceHop& h : t.hops) {
    h.role = r.str();
    const size_t k = r.count(8);
    h.top_index.resize(k);
    h.top_alpha.resize(k);
    for (size_t i = 0; i < k; ++i) {
      h.top_index[i] = r.i32();
      h.top_alpha[i] = r.f32();
    }
    h.j_star = r.i32();
    h.p_hat = get_opt_xy(r);
  }
  t.offset = get_opt_xy(r);
  return t;
}

}  // namespace

Trace trace_summary(Trace t) {
  // Swapped with empty vectors so their memory goes too (`v = {}` keeps the capacity).
  std::vector<Vec2f>().swap(t.token_c);
  std::vector<float>().swap(t.token_a);
  std::vector<int>().swap(t.beta_index);
  std::vector<float>().swap(t.beta);
  return t;
}

std::string TraceIndex::cache_entry(const std::string& cache_dir, const std::string& path) {
  const auto s = stamp_file(path);
  return cache_entry_path(cache_dir, "traces", s ? s->path : path);
}

TraceIndex TraceIndex::open(const std::string& path, const std::string& cache_dir) {
  if (const std::string p = input_problem(path, "a traces file (.jsonl)"); !p.empty()) throw std::runtime_error(p);
  TraceIndex ix;
  ix.path_ = path;
  const auto stamp = stamp_file(path);
  if (!stamp) throw std::runtime_error(path + ": cannot open (no such file)");
  ix.stamp_ = *stamp;
  const std::string entry = cache_entry_path(cache_dir, "traces", ix.stamp_.path);  // as cache_entry() names it
  if (ix.read_cache(entry)) return ix;

  for_each_trace_in_file(path, [&](Trace&& t, const TraceLineRef& q, const TraceLineRef& b) {
    for (float a : t.token_a) {
      if (!ix.a_range_) ix.a_range_ = std::make_pair(a, a);
      ix.a_range_->first = std::min(ix.a_range_->first, a);
      ix.a_range_->second = std::max(ix.a_range_->second, a);
    }
    ix.summaries_.push_back(trace_summary(std::move(t)));
    ix.question_.push_back(q);
    ix.block_.push_back(b);
  });
  // The file must not have changed while it was read, or the offsets would not be its own.
  if (const auto after = stamp_file(path); !after || !(*after == ix.stamp_))
    throw std::runtime_error(path + ": changed while it was read; open it again");
  if (!entry.empty()) ix.cache_note_ = write_cache_entry(entry, kMagic, {ix.stamp_}, ix.cache_body());
  return ix;
}

std::string TraceIndex::cache_body() const {
  CacheWriter w;
  w.boolean(a_range_.has_value());
  if (a_range_) {
    w.f32(a_range_->first);
    w.f32(a_range_->second);
  }
  w.u64(summaries_.size());
  for (size_t i = 0; i < summaries_.size(); ++i) {
    put_ref(w, question_[i]);
    put_ref(w, block_[i]);
    put_summary(w, summaries_[i]);
  }
  return w.bytes();
}

bool TraceIndex::read_cache(const std::string& entry) {
  auto r = open_cache_entry(entry, kMagic);
  if (!r) return false;
  try {
    if (r->boolean()) {
      const float lo = r->f32(), hi = r->f32();
      a_range_ = std::make_pair(lo, hi);
    }
    const size_t n = r->count(60);
    summaries_.reserve(n);
    for (size_t i = 0; i < n; ++i) {
      question_.push_back(get_ref(*r));
      block_.push_back(get_ref(*r));
      summaries_.push_back(get_summary(*r));
    }
    if (!r->at_end()) throw CacheFormatError("cache entry: bytes after the last trace");
  } catch (const CacheFormatError&) {  // a damaged entry: read the file instead
    summaries_.clear();
    question_.clear();
    block_.clear();
    a_range_.reset();
    return false;
  }
  from_cache_ = true;
  return true;
}

Trace TraceIndex::load(size_t i) const {
  const auto now = stamp_file(path_);
  if (!now || !(*now == stamp_))
    throw std::runtime_error(path_ + ": changed since it was opened (size or modification time); open it again");
  return read_trace_at(path_, question_.at(i), block_.at(i));
}

}  // namespace model
