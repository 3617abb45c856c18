// `spatiallidar render`: figures without a display, as PNG (OSMesa) or as SVG / PDF (vector
// export of the same figure data), by the output's extension. One figure, or a batch from an
// id list and a recipe, rendered by N worker threads with a context each.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <future>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_args.h"
#include "model/dataset.h"
#include "model/input_file.h"
#include "model/output_file.h"
#include "model/progress.h"
#include "model/qa/generator.h"
#include "model/qa_record.h"
#include "model/record_index.h"
#include "model/trace.h"
#include "viz/bev_layers.h"
#include "viz/figure_builders.h"
#include "viz/headless.h"
#include "viz/recipe.h"
#include "viz/vector_export.h"
#ifdef SL_HAVE_NET
#include "app/cli/net_bridge.h"
#endif

namespace app {
namespace {

const char* kUsage =
    "usage: spatiallidar render --dataroot D --figure KIND --out fig.png [options]\n"
    "       spatiallidar render --dataroot D --ids FILE --recipe recipe.json --out DIR [options]\n"
    "\n"
    "Renders BEV figures headless (no display needed): PNG, or SVG / PDF vector files with the\n"
    "text as text, chosen by the extension of --out (of the recipe's \"out\" in a batch).\n"
    "  KIND: scene (points by height/intensity, boxes by class, ego, range rings),\n"
    "        qa (question/answer, reference/target boxes, relation arrows, truth vs prediction),\n"
    "        scores (a_i over the point tokens), alpha (proposals, j*, NMS radius),\n"
    "        beta (zoom on N_ref: beta_i, p~, p^, the true centre), composite (2x2 of qa..beta).\n"
    "A batch (--ids) reads one QA id per line (sample tokens when there is no --qa); blank lines\n"
    "and '#' comments are skipped. A recipe (viz/recipe.h) sets extent, size, colormaps, per-sample\n"
    "or shared normalisation, top-k masking, layers and titles; the flags override it.\n";

std::vector<OptionDef> render_options() {
  return joined(dataset_option_defs(), {
          opt::sample.with_help("keyframe to draw (default: the QA record's, else the first keyframe)"),
          opt::qa.with_help("QA records (needed by qa and composite; --id names the record and its trace)"),
          text_option("id", "ID", "the QA record to draw"),
          opt::traces.with_help("traces JSONL (docs/traces.md) holding the record's trace"),
          opt::checkpoint.with_help("compute the trace now with the network ('default' = shipped model)"),
          choice_option("figure", "figure kind (a recipe's \"figure\" is used when absent)",
                        {"scene", "qa", "scores", "alpha", "beta", "composite"}),
          opt::out.with_help("the figure file: .png, .svg or .pdf (single), or the output folder (batch)", "PATH"),
          int_option("size", "N", "width = height in pixels (default 1024; overrides the recipe)", 64, 8192),
          choice_option("coloring", "point colours", {"height", "intensity"}),
          switch_option("objectness", "draw the points the objectness seed gate calls object-like over the scan"),
          real_option("extent", "M", "half-width of the view in metres (0 = the default)", 0, 500),
          text_option("title", "TEXT", "figure title (a template, as in a recipe)"),
          path_option("ids", "FILE", "batch: one QA id per line (sample tokens when there is no --qa)"),
          path_option("recipe", "R", "figure recipe JSON (viz/recipe.h)"),
          opt::jobs.with_help("batch worker threads (default 1)"),
          opt::shard.with_help("batch: only the i-th contiguous block (0-based) of the list's scans, so each scan is "
                               "loaded (and encoded, with --checkpoint) by one shard")});
}

struct Job {
  std::string id;          // QA id or sample token
  size_t scene_index = 0;  // into Dataset::keyframes
  const model::QaRecord* qa = nullptr;
  const model::Trace* trace = nullptr;
  std::string out;
  viz::FigureFormat format = viz::FigureFormat::png;
  std::shared_ptr<const viz::Figure> figure;  // built ahead (a single figure), else by the worker
};

// The format the output's extension names; any other extension is an error.
viz::FigureFormat format_of(const std::string& path, const std::string& what) {
  const auto f = viz::figure_format_for(path);
  if (!f) throw UsageError(what + " '" + path + "': unknown figure extension (use .png, .svg or .pdf)");
  return *f;
}

std::vector<std::pair<std::string, int>> read_ids(const std::string& path) {
  if (const std::string p = model::input_problem(path, "an id list"); !p.empty()) throw std::runtime_error(p);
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

// The figure settings: the recipe (if any) with the flags over it.
viz::Recipe recipe_from(const Args& args) {
  viz::Recipe recipe;
  if (args.has("recipe")) recipe = viz::read_recipe(args.required("recipe"));
  if (args.has("figure")) {
    recipe.kind = viz::figure_kind_from_name(args.required("figure")).value();  // one of the option's choices
  } else if (!recipe.kind_set) {
    throw UsageError("missing --figure KIND (or a recipe with \"figure\")");
  }
  viz::FigureOptions& opt = recipe.options;
  if (args.has("size")) opt.width = opt.height = int(args.get_int("size", 1024));
  if (args.has("coloring"))
    opt.coloring = args.required("coloring") == "height" ? viz::PointColoring::height : viz::PointColoring::intensity;
  if (args.has("objectness")) opt.layers.objectness = true;
  if (args.has("extent")) opt.extent_m = float(args.get_double("extent", 0));
  if (args.has("title")) recipe.title_template = args.required("title");
  return recipe;
}

// SL_RENDER_TIMING=1: one stderr line per phase (where the whole-process time goes).
// The cpu column is the whole process's; two timers run side by side while a single figure's
// context is made beside the loading (see cmd_render), each naming its thread.
class PhaseTimer {
 public:
  explicit PhaseTimer(const char* thread = "") : on_(std::getenv("SL_RENDER_TIMING") != nullptr), thread_(thread) {}
  void operator()(const char* what) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    const std::clock_t c = std::clock();
    std::fprintf(stderr, "render timing: %s%-22s wall %7.1f ms  cpu %7.1f ms\n", thread_, what,
                 std::chrono::duration<double, std::milli>(now - t_last_).count(),
                 1000.0 * double(c - c_last_) / CLOCKS_PER_SEC);
    t_last_ = now;
    c_last_ = c;
  }

 private:
  bool on_;
  const char* thread_;
  std::chrono::steady_clock::time_point t_last_ = std::chrono::steady_clock::now();
  std::clock_t c_last_ = std::clock();
};

// The dataset, the QA records and the traces a render draws from, and their index. Held in
// place (the index refers to these vectors).
struct RenderInputs {
  RenderInputs() = default;
  RenderInputs(const RenderInputs&) = delete;
  RenderInputs& operator=(const RenderInputs&) = delete;

  std::string dataroot, qa_path, traces_path;
  model::Dataset ds;
  std::vector<model::QaRecord> records;
  std::vector<model::Trace> traces;
  model::RecordIndex index;
  std::vector<model::Trace> computed;  // traces of --checkpoint, one per job

  size_t scene_of(const std::string& token, const std::string& where) const {
    const auto i = index.scene_index(token);
    if (!i)
      throw model::DataError(where + ": sample token '" + token + "' is not a keyframe of " + dataroot + " (" +
                             std::to_string(ds.keyframes.size()) + " keyframes)");
    return *i;
  }
};

void load_inputs(const Args& args, RenderInputs& in, PhaseTimer& phase) {
  const model::LoadOptions lo = dataset_options(args);
  in.dataroot = lo.dataroot;
  in.ds = model::load_dataset(lo);
  if (in.ds.keyframes.empty()) throw model::DataError(lo.dataroot + ": no keyframes to draw");
  phase("load_dataset");
  if (args.has("qa")) {
    in.qa_path = args.required("qa");
    in.records = model::read_qa_jsonl(in.qa_path);
  }
  if (args.has("traces")) {
    in.traces_path = args.required("traces");
    in.traces = model::read_traces_jsonl(in.traces_path);
  }
  in.index = model::RecordIndex(&in.ds.keyframes, &in.records, &in.traces);
}

// One job per id of --ids, or the one figure of --id / --sample.
std::vector<Job> make_jobs(const Args& args, const RenderInputs& in, bool batch) {
  std::vector<Job> jobs;
  auto add_job = [&](const std::string& id, const std::string& where) {
    Job j;
    j.id = id;
    if (!in.qa_path.empty()) {
      j.qa = in.index.record(id);
      if (!j.qa)
        throw model::DataError(where + ": id '" + id + "' is not in " + in.qa_path + " (" +
                               std::to_string(in.records.size()) + " records)");
      j.scene_index = in.scene_of(j.qa->sample_token, where);
      if (!in.traces_path.empty()) {
        j.trace = in.index.trace(id);
        if (!j.trace)
          throw model::DataError(in.traces_path + ": no trace for id '" + id + "' (" + std::to_string(in.traces.size()) +
                                 " traces)");
      }
    } else {
      j.scene_index = in.scene_of(id, where);
    }
    jobs.push_back(j);
  };
  if (batch) {
    const std::string ids_path = args.required("ids");
    for (const auto& [id, line] : read_ids(ids_path)) add_job(id, ids_path + ":" + std::to_string(line));
  } else if (args.has("id")) {
    add_job(args.required("id"), "--id");
    if (args.has("sample") && in.ds.keyframes[jobs[0].scene_index].sample_token != args.required("sample"))
      throw UsageError("--sample " + args.required("sample") + " is not the sample of record " + args.required("id"));
  } else {
    Job j;
    j.scene_index = args.has("sample") ? in.scene_of(args.required("sample"), "--sample") : 0;
    j.id = in.ds.keyframes[j.scene_index].sample_token;
    jobs.push_back(j);
  }
  return jobs;
}

// --shard i/n: the jobs of the i-th contiguous block of the batch's distinct scans (in the
// order the list first names them). "shared" normalisation would take its ranges per shard.
void shard_jobs(const Args& args, const viz::Recipe& recipe, std::vector<Job>& jobs) {
  const auto text = args.maybe("shard");
  if (!text) return;
  model::QaShard shard;
  try {
    shard = model::parse_shard(*text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--") + e.what());
  }
  if (shard.count > 1 && recipe.normalisation == viz::Normalisation::shared)
    throw UsageError("--shard with the recipe's \"normalisation\": \"shared\" would give each shard its own "
                     "ranges; use \"per_sample\" or fixed ranges");
  std::vector<size_t> scans;  // distinct scene indices, first-named first
  std::map<size_t, size_t> rank;
  for (const auto& j : jobs)
    if (rank.emplace(j.scene_index, scans.size()).second) scans.push_back(j.scene_index);
  const auto [begin, end] = model::shard_range(scans.size(), shard);
  std::vector<Job> kept;
  for (const auto& j : jobs) {
    const size_t r = rank[j.scene_index];
    if (r >= begin && r < end) kept.push_back(j);
  }
  jobs = std::move(kept);
}

// --checkpoint: the traces computed now (one session, scans encoded once each), before the
// parallel part.
void compute_traces(const Args& args, RenderInputs& in, std::vector<Job>& jobs) {
  if (!args.has("checkpoint")) return;
#ifdef SL_HAVE_NET
  // libtorch is loaded here, and only here (libspatiallidar_net.so).
  std::vector<NetTraceJob> net_jobs;
  for (const auto& j : jobs) net_jobs.push_back({j.scene_index, j.qa});
  in.computed = net_traces(args.required("checkpoint"), in.ds, net_jobs);
  for (size_t i = 0; i < jobs.size(); ++i) jobs[i].trace = &in.computed[i];
#else
  (void)in;
  (void)jobs;
  throw UsageError("--checkpoint needs a build with the network (configure with -DSL_WITH_TORCH=ON so sl_net is "
                   "built); this build can draw a traces file: --traces T");
#endif
}

// Each job's file and format: --out itself, or in a batch the recipe's "out" inside --out DIR
// (made once every name is known to be good and distinct).
void name_outputs(std::vector<Job>& jobs, const RenderInputs& in, const viz::Recipe& recipe, const std::string& out,
                  bool batch) {
  if (!batch) {
    jobs[0].out = out;
    jobs[0].format = format_of(out, "--out");
    return;
  }
  const std::string kind_name = viz::figure_kind_name(recipe.kind);
  std::map<std::string, std::string> seen;
  for (auto& j : jobs) {
    const std::string& sample = in.ds.keyframes[j.scene_index].sample_token;
    j.out = (std::filesystem::path(out) /
             viz::safe_file_name(
                 viz::expand_template(recipe.out_template, j.id, sample, j.qa ? j.qa->question : "", kind_name)))
                .string();
    j.format = format_of(j.out, "recipe \"out\" gives");
    if (!seen.emplace(j.out, j.id).second)
      throw std::runtime_error("recipe \"out\": ids '" + seen[j.out] + "' and '" + j.id + "' both write " + j.out);
  }
  std::filesystem::create_directories(out);
}

// No figure may overwrite a file the command reads (model/output_file.h).
void check_render_outputs(const Args& args, const RenderInputs& in, const std::vector<Job>& jobs) {
  std::vector<std::string> inputs = model::dataset_inputs(in.ds), outputs;
  for (const char* flag : {"qa", "traces", "checkpoint", "ids", "recipe"})
    if (args.has(flag)) inputs.push_back(args.required(flag));
  for (const auto& j : jobs) outputs.push_back(j.out);
  model::check_outputs(outputs, inputs);
}

// "normalisation": "shared": one range per quantity over the whole batch.
void share_ranges(viz::FigureOptions& opt, const std::vector<Job>& jobs, const RenderInputs& in) {
  std::vector<float> pv, av, alv, bv;
  for (const auto& j : jobs) {
    if (!opt.point_range) {
      model::Scene s = in.ds.keyframes[j.scene_index];
      model::load_points(s);
      for (const auto& p : s.points) pv.push_back(viz::scan_value(p, opt.coloring));
    }
    if (j.trace) {
      av.insert(av.end(), j.trace->token_a.begin(), j.trace->token_a.end());
      for (const auto& pr : j.trace->proposals) alv.push_back(pr.alpha);
      bv.insert(bv.end(), j.trace->beta.begin(), j.trace->beta.end());
    }
  }
  if (!opt.point_range && !pv.empty()) opt.point_range = viz::percentile_range(std::move(pv), 0.01f, 0.99f);
  if (!opt.score_range && !av.empty()) opt.score_range = viz::percentile_range(std::move(av), 0, 1);
  if (!opt.alpha_range && !alv.empty()) opt.alpha_range = viz::ScalarRange{0, viz::percentile_range(alv, 0, 1).hi};
  if (!opt.beta_range && !bv.empty()) opt.beta_range = viz::ScalarRange{0, viz::percentile_range(bv, 0, 1).hi};
}

// The figure of one job: its scan loaded, the title expanded, the builder run.
viz::Figure figure_of(const Job& j, const RenderInputs& in, const viz::Recipe& recipe, PhaseTimer& phase) {
  model::Scene s = in.ds.keyframes[j.scene_index];
  model::load_points(s);
  phase("load_points");
  viz::FigureOptions o = recipe.options;
  if (!recipe.title_template.empty())
    o.title = viz::expand_template(recipe.title_template, j.id, s.sample_token, j.qa ? j.qa->question : "",
                                   viz::figure_kind_name(recipe.kind));
  try {
    viz::Figure fig = viz::build_figure(recipe.kind, s, j.qa, j.trace, o);
    phase("build figure");
    return fig;
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(j.id + ": " + e.what());
  }
}

// Each worker owns a headless context (fonts and shaders built once per worker), made for its
// first PNG: vector files need no GL. A worker encodes and writes each PNG on a thread beside it
// while it loads and draws the next figure (one PNG in flight per worker; the PNG is ~40 % of a
// batch figure's time). The first error stops every worker and is rethrown.
// `premade`, when given, is the calling thread's context (made while the inputs were read); it
// serves the one worker that runs on this thread.
void render_jobs(const std::vector<Job>& jobs, const RenderInputs& in, const viz::Recipe& recipe, int n_threads,
                 PhaseTimer& phase, std::unique_ptr<viz::HeadlessRenderer> premade = nullptr) {
  const viz::FigureOptions& opt = recipe.options;
  std::atomic<size_t> next{0}, drawn{0};
  model::Progress progress("render", static_cast<int64_t>(jobs.size()), "figures",
                           jobs.size() > 1 && model::Progress::stderr_is_terminal());
  std::mutex err_mu;
  std::string first_error;
  auto worker = [&](std::unique_ptr<viz::HeadlessRenderer> r) {
    std::future<void> png;  // the previous figure's PNG, written while this one is drawn
    try {
      for (size_t i; (i = next.fetch_add(1)) < jobs.size();) {
        {
          std::lock_guard<std::mutex> lk(err_mu);
          if (!first_error.empty()) return;
        }
        const Job& j = jobs[i];
        std::shared_ptr<const viz::Figure> built = j.figure;
        if (!built) built = std::make_shared<const viz::Figure>(figure_of(j, in, recipe, phase));
        const viz::Figure& fig = *built;
        if (j.format != viz::FigureFormat::png) {
          viz::write_vector_figure(j.out, fig, j.format);
          phase("write vector figure");
          progress.update(static_cast<int64_t>(++drawn));
          continue;
        }
        if (!r) {
          r = std::make_unique<viz::HeadlessRenderer>(opt.width, opt.height);
          phase("context + renderer");
        }
        viz::Image img = r->render(fig);
        phase("render + read pixels");
        if (png.valid()) png.get();  // rethrows that write's error
        if (jobs.size() == 1) {      // nothing to overlap with
          viz::write_png(j.out, img);
        } else {
          png = std::async(std::launch::async, [img = std::move(img), path = j.out] { viz::write_png(path, img); });
        }
        phase("write png");
        progress.update(static_cast<int64_t>(++drawn));
      }
      if (png.valid()) png.get();
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lk(err_mu);
      if (first_error.empty()) first_error = e.what();
    }
  };
  if (n_threads <= 1) {
    worker(std::move(premade));
  } else {
    std::vector<std::thread> pool;
    for (int k = 0; k < n_threads; ++k) pool.emplace_back(worker, nullptr);
    for (auto& t : pool) t.join();
  }
  progress.finish();
  if (!first_error.empty()) throw std::runtime_error(first_error);
}

}  // namespace

int cmd_render(int argc, char** argv) {
  Args args(argc, argv, kUsage, render_options());
  if (args.answered_help()) return 0;
  if (args.has("traces") && args.has("checkpoint")) throw UsageError("give --traces or --checkpoint, not both");
  if (args.has("ids") && (args.has("id") || args.has("sample")))
    throw UsageError("--ids renders a batch; do not combine it with --id or --sample");
  if (args.has("shard") && !args.has("ids")) throw UsageError("--shard splits a batch: it needs --ids FILE");
  if (args.has("id") && !args.has("qa")) throw UsageError("--id needs --qa FILE");
  const bool batch = args.has("ids");
  const std::string out = args.required("out");
  // A single figure's format, before any data is read (an unknown extension is refused here).
  const bool single_png = !batch && format_of(out, "--out") == viz::FigureFormat::png;
  viz::Recipe recipe = recipe_from(args);
  const int jobs_n = int(args.get_int("jobs", 1));

  PhaseTimer phase;
  phase("process start");
  // The inputs are read, the jobs made and their outputs checked on a second thread, and a
  // single figure built there too. For a single PNG this thread meanwhile makes the OSMesa
  // context and the renderer, the larger part of a one-figure run. The loading's errors are
  // reported first, as if the two had run in turn; the context's (no OSMesa) only when the
  // inputs were good.
  RenderInputs in;
  std::vector<Job> jobs;
  const int width = recipe.options.width, height = recipe.options.height;  // share_ranges writes the options
  auto prepare = std::async(std::launch::async, [&] {
    PhaseTimer load_phase("[inputs] ");
    load_inputs(args, in, load_phase);
    jobs = make_jobs(args, in, batch);
    shard_jobs(args, recipe, jobs);
    if (jobs.empty()) return;
    compute_traces(args, in, jobs);
    name_outputs(jobs, in, recipe, out, batch);
    check_render_outputs(args, in, jobs);
    if (recipe.normalisation == viz::Normalisation::shared) share_ranges(recipe.options, jobs, in);
    load_phase("jobs ready");
    if (!batch) jobs[0].figure = std::make_shared<const viz::Figure>(figure_of(jobs[0], in, recipe, load_phase));
  });
  std::unique_ptr<viz::HeadlessRenderer> context;
  std::exception_ptr context_error;
  if (single_png) {
    try {
      context = std::make_unique<viz::HeadlessRenderer>(width, height);
    } catch (...) {
      context_error = std::current_exception();
    }
    phase("context + renderer");
  }
  prepare.get();  // rethrows the loading's error
  if (jobs.empty()) {  // more shards than scans: this one has nothing to draw
    std::fprintf(stderr, "shard %s: no scans of the list fall in this shard; nothing to render\n",
                 args.required("shard").c_str());
    return 0;
  }
  if (context_error) std::rethrow_exception(context_error);

  const auto t0 = std::chrono::steady_clock::now();
  const int n_threads = std::min<int>(jobs_n, int(jobs.size()));
  render_jobs(jobs, in, recipe, n_threads, phase, std::move(context));
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (batch)
    std::fprintf(stderr, "wrote %zu %s figures to %s in %.2f s (%d jobs)\n", jobs.size(),
                 viz::figure_kind_name(recipe.kind), out.c_str(), secs, n_threads);
  return 0;
}

}  // namespace app
