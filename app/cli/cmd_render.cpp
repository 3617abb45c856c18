// `spatiallidar render`: figures to PNG without a display (OSMesa). One figure, or a
// batch from an id list and a recipe, rendered by N worker threads with a context each.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_args.h"
#include "model/dataset.h"
#include "model/output_file.h"
#include "model/qa_record.h"
#include "model/trace.h"
#include "viz/figure_builders.h"
#include "viz/headless.h"
#include "viz/recipe.h"
#ifdef SL_HAVE_NET
#include "app/cli/net_bridge.h"
#endif

namespace app {
namespace {

const char* kUsage =
    "usage: spatiallidar render --dataroot D [--sample TOKEN] [--qa qa.jsonl --id ID]\n"
    "                           [--traces T | --checkpoint C] --figure KIND --out fig.png [--size 1024]\n"
    "       spatiallidar render --dataroot D --ids FILE [--qa qa.jsonl] [--traces T | --checkpoint C]\n"
    "                           --recipe recipe.json --out DIR [--jobs N]\n"
    "\n"
    "Renders BEV figures headless (no display needed) to PNG.\n"
    "  KIND: scene (points by height/intensity, boxes by class, ego, range rings),\n"
    "        qa (question/answer, reference/target boxes, relation arrows, truth vs prediction),\n"
    "        scores (a_i over the point tokens), alpha (proposals, j*, NMS radius),\n"
    "        beta (zoom on N_ref: beta_i, p~, p^, the true centre), composite (2x2 of qa..beta).\n"
    "\n"
    "  --dataroot D      dataset root; --format nuscenes|kitti|pcd, --version V as for `info`\n"
    "  --sample TOKEN    keyframe to draw (default: the QA record's, else the first keyframe)\n"
    "  --qa FILE --id ID the QA record (needed by qa and composite; names the trace)\n"
    "  --traces T        traces JSONL (SPEC-MODEL section 6) holding the record's trace\n"
    "  --checkpoint C    compute the trace now with the network ('default' = shipped model)\n"
    "  --figure KIND     figure kind (a recipe's \"figure\" is used when absent)\n"
    "  --size N          width = height in pixels (default 1024; overrides the recipe)\n"
    "  --coloring height|intensity, --extent M (half-width in metres), --title TEXT\n"
    "  --ids FILE        batch: one QA id per line (sample tokens when there is no --qa);\n"
    "                    blank lines and '#' comments are skipped\n"
    "  --recipe R        figure recipe JSON (see viz/recipe.h): extent, size, colormaps,\n"
    "                    per-sample or shared normalisation, top-k masking, layers, titles\n"
    "  --out PATH        the PNG (single) or the output folder (batch)\n"
    "  --jobs N          batch worker threads (default 1)\n";

struct Job {
  std::string id;          // QA id or sample token
  size_t scene_index = 0;  // into Dataset::keyframes
  const model::QaRecord* qa = nullptr;
  const model::Trace* trace = nullptr;
  std::string out;
};

std::vector<std::pair<std::string, int>> read_ids(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the id list");
  std::vector<std::pair<std::string, int>> ids;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos || line[b] == '#') continue;
    const auto e = line.find_last_not_of(" \t\r");
    ids.push_back({line.substr(b, e - b + 1), n});
  }
  if (ids.empty()) throw std::runtime_error(path + ": no ids in the list");
  return ids;
}

// Range over the batch of one quantity, for "normalisation": "shared".
viz::ScalarRange span(std::vector<float>& v, float q_lo, float q_hi) {
  if (v.empty()) return {0, 1};
  auto at = [&](float q) {
    const size_t k = std::min(v.size() - 1, size_t(q * float(v.size() - 1) + 0.5f));
    std::nth_element(v.begin(), v.begin() + long(k), v.end());
    return v[k];
  };
  viz::ScalarRange r{at(q_lo), at(q_hi)};
  if (!(r.hi > r.lo)) r.hi = r.lo + 1e-3f;
  return r;
}

}  // namespace

int cmd_render(int argc, char** argv) {
  Args args(argc, argv, kUsage);
  if (args.help()) {
    std::printf("%s", kUsage);
    return 0;
  }
  args.reject_unknown({"dataroot", "format", "version", "sample", "qa", "id", "traces", "checkpoint", "figure", "out",
                       "size", "ids", "recipe", "jobs", "coloring", "extent", "title"});
  if (!args.positional().empty()) throw UsageError("unexpected argument '" + args.positional()[0] + "'");
  if (args.has("traces") && args.has("checkpoint")) throw UsageError("give --traces or --checkpoint, not both");
  if (args.has("ids") && (args.has("id") || args.has("sample")))
    throw UsageError("--ids renders a batch; do not combine it with --id or --sample");
  if (args.has("id") && !args.has("qa")) throw UsageError("--id needs --qa FILE");
  const bool batch = args.has("ids");
  const std::string out = args.required("out");

  viz::Recipe recipe;
  if (args.has("recipe")) recipe = viz::read_recipe(args.required("recipe"));
  if (args.has("figure")) {
    const auto k = viz::figure_kind_from_name(args.required("figure"));
    if (!k) throw UsageError("unknown --figure '" + args.required("figure") + "' (scene, qa, scores, alpha, beta, composite)");
    recipe.kind = *k;
  } else if (!recipe.kind_set) {
    throw UsageError("missing --figure KIND (or a recipe with \"figure\")");
  }
  viz::FigureOptions& opt = recipe.options;
  if (args.has("size")) {
    const long s = args.get_int("size", 1024);
    if (s < 64 || s > 8192) throw UsageError("--size must be 64..8192");
    opt.width = opt.height = int(s);
  }
  if (args.has("coloring")) {
    const std::string c = args.required("coloring");
    if (c != "height" && c != "intensity") throw UsageError("--coloring must be height or intensity");
    opt.coloring = c == "height" ? viz::PointColoring::height : viz::PointColoring::intensity;
  }
  if (args.has("extent")) {
    const double e = args.get_double("extent", 0);
    if (e < 0 || e > 500) throw UsageError("--extent must be 0 (default) to 500 metres, as in a recipe");
    opt.extent_m = float(e);
  }
  if (args.has("title")) recipe.title_template = args.required("title");
  const int jobs_n = int(std::clamp(args.get_int("jobs", 1), 1L, 64L));

  // SL_RENDER_TIMING=1: one stderr line per phase (where the whole-process time goes).
  const bool timing = std::getenv("SL_RENDER_TIMING") != nullptr;
  auto t_last = std::chrono::steady_clock::now();
  std::clock_t c_last = std::clock();
  auto phase = [&](const char* what) {
    if (!timing) return;
    const auto now = std::chrono::steady_clock::now();
    const std::clock_t c = std::clock();
    std::fprintf(stderr, "render timing: %-22s wall %7.1f ms  cpu %7.1f ms\n", what,
                 std::chrono::duration<double, std::milli>(now - t_last).count(),
                 1000.0 * double(c - c_last) / CLOCKS_PER_SEC);
    t_last = now;
    c_last = c;
  };
  phase("process start");

  // Data.
  const model::LoadOptions lo = dataset_options(args);
  model::Dataset ds = model::load_dataset(lo);
  if (ds.keyframes.empty()) throw model::DataError(lo.dataroot + ": no keyframes to draw");
  phase("load_dataset");
  std::map<std::string, size_t> by_token;
  for (size_t i = 0; i < ds.keyframes.size(); ++i) by_token[ds.keyframes[i].sample_token] = i;
  auto scene_of = [&](const std::string& token, const std::string& where) {
    auto it = by_token.find(token);
    if (it == by_token.end())
      throw model::DataError(where + ": sample token '" + token + "' is not a keyframe of " + lo.dataroot + " (" +
                             std::to_string(ds.keyframes.size()) + " keyframes)");
    return it->second;
  };

  std::vector<model::QaRecord> records;
  std::map<std::string, const model::QaRecord*> by_id;
  if (args.has("qa")) {
    records = model::read_qa_jsonl(args.required("qa"));
    for (const auto& r : records) by_id[r.id] = &r;
  }
  std::vector<model::Trace> traces;
  std::map<std::string, const model::Trace*> trace_of;
  if (args.has("traces")) {
    traces = model::read_traces_jsonl(args.required("traces"));
    for (const auto& t : traces) trace_of[t.qa_id] = &t;
  }

  // Jobs.
  std::vector<Job> jobs;
  auto add_job = [&](const std::string& id, const std::string& where) {
    Job j;
    j.id = id;
    if (args.has("qa")) {
      auto it = by_id.find(id);
      if (it == by_id.end())
        throw model::DataError(where + ": id '" + id + "' is not in " + args.required("qa") + " (" +
                               std::to_string(records.size()) + " records)");
      j.qa = it->second;
      j.scene_index = scene_of(j.qa->sample_token, where);
      if (args.has("traces")) {
        auto t = trace_of.find(id);
        if (t == trace_of.end())
          throw model::DataError(args.required("traces") + ": no trace for id '" + id + "' (" +
                                 std::to_string(traces.size()) + " traces)");
        j.trace = t->second;
      }
    } else {
      j.scene_index = scene_of(id, where);
    }
    jobs.push_back(j);
  };
  if (batch) {
    const std::string ids_path = args.required("ids");
    for (const auto& [id, line] : read_ids(ids_path)) add_job(id, ids_path + ":" + std::to_string(line));
  } else if (args.has("id")) {
    add_job(args.required("id"), "--id");
    if (args.has("sample") && ds.keyframes[jobs[0].scene_index].sample_token != args.required("sample"))
      throw UsageError("--sample " + args.required("sample") + " is not the sample of record " + args.required("id"));
  } else {
    Job j;
    j.scene_index = args.has("sample") ? scene_of(args.required("sample"), "--sample") : 0;
    j.id = ds.keyframes[j.scene_index].sample_token;
    jobs.push_back(j);
  }

  // Traces computed now (one session, scans encoded once each), before the parallel part.
  std::vector<model::Trace> computed;
  if (args.has("checkpoint")) {
#ifdef SL_HAVE_NET
    // libtorch is loaded here, and only here (libspatiallidar_net.so).
    std::vector<NetTraceJob> net_jobs;
    for (const auto& j : jobs) net_jobs.push_back({j.scene_index, j.qa});
    computed = net_traces(args.required("checkpoint"), ds, net_jobs);
    for (size_t i = 0; i < jobs.size(); ++i) jobs[i].trace = &computed[i];
#else
    throw UsageError("--checkpoint needs a build with the network (configure with -DSL_WITH_TORCH=ON so sl_net is "
                     "built); this build can draw a traces file: --traces T");
#endif
  }

  // Output names.
  const std::string kind_name = viz::figure_kind_name(recipe.kind);
  if (batch) {
    std::filesystem::create_directories(out);
    std::map<std::string, std::string> seen;
    for (auto& j : jobs) {
      const std::string& sample = ds.keyframes[j.scene_index].sample_token;
      j.out = (std::filesystem::path(out) /
               viz::safe_file_name(viz::expand_template(recipe.out_template, j.id, sample, j.qa ? j.qa->question : "",
                                                        kind_name)))
                  .string();
      if (!seen.emplace(j.out, j.id).second)
        throw std::runtime_error("recipe \"out\": ids '" + seen[j.out] + "' and '" + j.id + "' both write " + j.out);
    }
  } else {
    jobs[0].out = out;
  }
  std::vector<std::string> inputs = model::dataset_inputs(ds), outputs;
  for (const char* flag : {"qa", "traces", "checkpoint", "ids", "recipe"})
    if (args.has(flag)) inputs.push_back(args.required(flag));
  for (const auto& j : jobs) outputs.push_back(j.out);
  model::check_outputs(outputs, inputs);

  // Shared normalisation: one range per quantity over the whole batch.
  if (recipe.normalisation == viz::Normalisation::shared) {
    std::vector<float> pv, av, alv, bv;
    for (const auto& j : jobs) {
      if (!opt.point_range) {
        model::Scene s = ds.keyframes[j.scene_index];
        model::load_points(s);
        for (const auto& p : s.points) pv.push_back(opt.coloring == viz::PointColoring::height ? p.z : p.intensity);
      }
      if (j.trace) {
        av.insert(av.end(), j.trace->token_a.begin(), j.trace->token_a.end());
        for (const auto& pr : j.trace->proposals) alv.push_back(pr.alpha);
        bv.insert(bv.end(), j.trace->beta.begin(), j.trace->beta.end());
      }
    }
    if (!opt.point_range && !pv.empty()) opt.point_range = span(pv, 0.01f, 0.99f);
    if (!opt.score_range && !av.empty()) opt.score_range = span(av, 0, 1);
    if (!opt.alpha_range && !alv.empty()) opt.alpha_range = viz::ScalarRange{0, span(alv, 0, 1).hi};
    if (!opt.beta_range && !bv.empty()) opt.beta_range = viz::ScalarRange{0, span(bv, 0, 1).hi};
  }

  // Render: each worker owns a headless context (fonts and shaders built once per worker).
  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<size_t> next{0};
  std::mutex err_mu;
  std::string first_error;
  auto worker = [&]() {
    try {
      viz::HeadlessRenderer r(opt.width, opt.height);
      phase("context + renderer");
      for (size_t i; (i = next.fetch_add(1)) < jobs.size();) {
        {
          std::lock_guard<std::mutex> lk(err_mu);
          if (!first_error.empty()) return;
        }
        const Job& j = jobs[i];
        model::Scene s = ds.keyframes[j.scene_index];
        model::load_points(s);
        phase("load_points");
        viz::FigureOptions o = opt;
        if (!recipe.title_template.empty())
          o.title = viz::expand_template(recipe.title_template, j.id, s.sample_token, j.qa ? j.qa->question : "", kind_name);
        viz::Figure fig;
        try {
          fig = viz::build_figure(recipe.kind, s, j.qa, j.trace, o);
        } catch (const std::invalid_argument& e) {
          throw std::runtime_error(j.id + ": " + e.what());
        }
        phase("build figure");
        const viz::Image img = r.render(fig);
        phase("render + read pixels");
        viz::write_png(j.out, img);
        phase("write png");
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lk(err_mu);
      if (first_error.empty()) first_error = e.what();
    }
  };
  const int n_threads = std::min<int>(jobs_n, int(jobs.size()));
  if (n_threads <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int k = 0; k < n_threads; ++k) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (!first_error.empty()) throw std::runtime_error(first_error);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (batch)
    std::fprintf(stderr, "wrote %zu %s figures to %s in %.2f s (%d jobs)\n", jobs.size(), kind_name.c_str(), out.c_str(),
                 secs, n_threads);
  return 0;
}

}  // namespace app
