// Figure recipes from JSON, strictly: every key is known and typed, or the file is refused.
#include "viz/recipe.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "model/input_file.h"

namespace viz {
namespace {

using json = nlohmann::json;

[[noreturn]] void bad(const std::string& where, const std::string& key, const std::string& what) {
  throw std::runtime_error(where + ": " + key + ": " + what);
}

void known_keys(const json& j, const std::set<std::string>& keys, const std::string& where, const std::string& ctx) {
  for (auto it = j.begin(); it != j.end(); ++it)
    if (!keys.count(it.key())) {
      std::string list;
      for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
      bad(where, ctx + it.key(), "unknown key (expected one of: " + list + ")");
    }
}

int get_int(const json& j, const std::string& key, const std::string& where, int lo, int hi) {
  if (!j.is_number_integer()) bad(where, key, "expected an integer");
  const std::string range = "expected " + std::to_string(lo) + ".." + std::to_string(hi);
  if (j.is_number_unsigned() && j.get<uint64_t>() > uint64_t(hi)) bad(where, key, range);
  const long v = j.get<long>();
  if (v < lo || v > hi) bad(where, key, range);
  return int(v);
}

float get_float(const json& j, const std::string& key, const std::string& where) {
  if (!j.is_number()) bad(where, key, "expected a number");
  const double v = j.get<double>();  // 1e300 would not fit a float: refused, not made infinite
  if (!std::isfinite(v) || std::fabs(v) > 1e30) bad(where, key, "expected a finite number up to 1e30, got " + j.dump());
  return float(v);
}

std::string get_string(const json& j, const std::string& key, const std::string& where) {
  if (!j.is_string()) bad(where, key, "expected a string");
  return j.get<std::string>();
}

bool get_bool(const json& j, const std::string& key, const std::string& where) {
  if (!j.is_boolean()) bad(where, key, "expected true or false");
  return j.get<bool>();
}

ScalarRange get_range(const json& j, const std::string& key, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    bad(where, key, "expected [lo, hi]");
  ScalarRange r{get_float(j[0], key, where), get_float(j[1], key, where)};
  if (!(r.hi > r.lo)) bad(where, key, "expected lo < hi");
  return r;
}

Colormap get_cmap(const json& j, const std::string& key, const std::string& where) {
  const std::string s = get_string(j, key, where);
  const auto c = colormap_from_name(s);
  if (!c) bad(where, key, "unknown colormap '" + s + "' (viridis, cividis, turbo, magma, greys)");
  return *c;
}

}  // namespace

Recipe parse_recipe(const std::string& text, const std::string& where) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw std::runtime_error(where + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(where + ": a recipe is a JSON object");
  known_keys(j, {"figure", "size", "width", "height", "extent_m", "colormap", "score_colormap", "coloring",
                 "normalisation", "normalization", "ranges", "top_k", "point_size_px", "layers", "title", "out"},
             where, "");
  Recipe r;
  FigureOptions& o = r.options;
  if (j.contains("figure")) {
    const std::string k = get_string(j["figure"], "figure", where);
    const auto kind = figure_kind_from_name(k);
    if (!kind) bad(where, "figure", "unknown kind '" + k + "' (scene, qa, scores, alpha, beta, composite)");
    r.kind = *kind;
    r.kind_set = true;
  }
  if (j.contains("size")) o.width = o.height = get_int(j["size"], "size", where, 64, 8192);
  if (j.contains("width")) o.width = get_int(j["width"], "width", where, 64, 8192);
  if (j.contains("height")) o.height = get_int(j["height"], "height", where, 64, 8192);
  if (j.contains("extent_m")) {
    o.extent_m = get_float(j["extent_m"], "extent_m", where);
    if (o.extent_m < 0 || o.extent_m > 500) bad(where, "extent_m", "expected 0 (default) to 500 metres");
  }
  if (j.contains("colormap")) o.point_cmap = get_cmap(j["colormap"], "colormap", where);
  if (j.contains("score_colormap")) o.score_cmap = get_cmap(j["score_colormap"], "score_colormap", where);
  if (j.contains("coloring")) {
    const std::string c = get_string(j["coloring"], "coloring", where);
    if (c == "height") o.coloring = PointColoring::height;
    else if (c == "intensity") o.coloring = PointColoring::intensity;
    else bad(where, "coloring", "expected \"height\" or \"intensity\"");
  }
  for (const char* key : {"normalisation", "normalization"}) {
    if (!j.contains(key)) continue;
    const std::string n = get_string(j[key], key, where);
    if (n == "per_sample") r.normalisation = Normalisation::per_sample;
    else if (n == "shared") r.normalisation = Normalisation::shared;
    else bad(where, key, "expected \"per_sample\" or \"shared\"");
  }
  if (j.contains("ranges")) {
    const json& g = j["ranges"];
    if (!g.is_object()) bad(where, "ranges", "expected an object");
    known_keys(g, {"points", "a_i", "alpha", "beta"}, where, "ranges.");
    if (g.contains("points")) o.point_range = get_range(g["points"], "ranges.points", where);
    if (g.contains("a_i")) o.score_range = get_range(g["a_i"], "ranges.a_i", where);
    if (g.contains("alpha")) o.alpha_range = get_range(g["alpha"], "ranges.alpha", where);
    if (g.contains("beta")) o.beta_range = get_range(g["beta"], "ranges.beta", where);
  }
  if (j.contains("top_k")) {
    const json& t = j["top_k"];
    if (!t.is_object()) bad(where, "top_k", "expected an object {\"mask\": k, \"label\": k}");
    known_keys(t, {"mask", "label"}, where, "top_k.");
    if (t.contains("mask")) o.mask_top_k = get_int(t["mask"], "top_k.mask", where, 0, 1 << 24);
    if (t.contains("label")) o.label_top_k = get_int(t["label"], "top_k.label", where, 0, 96);
  }
  if (j.contains("point_size_px")) {
    o.point_size_px = get_float(j["point_size_px"], "point_size_px", where);
    if (o.point_size_px < 0 || o.point_size_px > 64) bad(where, "point_size_px", "expected 0 (default) to 64");
  }
  if (j.contains("layers")) {
    const json& l = j["layers"];
    if (!l.is_object()) bad(where, "layers", "expected an object of true/false");
    known_keys(l, {"points", "boxes", "box_labels", "range_rings", "ego", "relations", "prediction", "hit_rings",
                   "proposals", "n_ref", "hops", "objectness", "legend", "colorbar", "scale_bar", "axes"},
               where, "layers.");
    FigureLayers& L = o.layers;
    auto set = [&](const char* k, bool& v) {
      if (l.contains(k)) v = get_bool(l[k], std::string("layers.") + k, where);
    };
    set("points", L.points);
    set("boxes", L.boxes);
    set("box_labels", L.box_labels);
    set("range_rings", L.range_rings);
    set("ego", L.ego);
    set("relations", L.relations);
    set("prediction", L.prediction);
    set("hit_rings", L.hit_rings);
    set("proposals", L.proposals);
    set("n_ref", L.n_ref);
    set("hops", L.hops);
    set("objectness", L.objectness);
    set("legend", L.legend);
    set("colorbar", L.colorbar);
    set("scale_bar", L.scale_bar);
    set("axes", L.axes);
  }
  if (j.contains("title")) r.title_template = get_string(j["title"], "title", where);
  if (j.contains("out")) {
    r.out_template = get_string(j["out"], "out", where);
    if (r.out_template.empty()) bad(where, "out", "expected a file name template");
  }
  return r;
}

Recipe read_recipe(const std::string& path) {
  if (const std::string p = model::input_problem(path, "a recipe JSON file"); !p.empty()) throw std::runtime_error(p);
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the recipe");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_recipe(ss.str(), path);
}

std::string expand_template(const std::string& tmpl, const std::string& id, const std::string& sample,
                            const std::string& question, const std::string& figure) {
  std::string out;
  for (size_t i = 0; i < tmpl.size();) {
    bool done = false;
    for (const auto& [key, val] : {std::pair<std::string, const std::string*>{"{id}", &id},
                                   {"{sample}", &sample}, {"{question}", &question}, {"{figure}", &figure}}) {
      if (tmpl.compare(i, key.size(), key) == 0) {
        out += *val;
        i += key.size();
        done = true;
        break;
      }
    }
    if (!done) out += tmpl[i++];
  }
  return out;
}

std::string safe_file_name(const std::string& s) {
  std::string o = s;
  for (char& c : o)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-')) c = '_';
  return o;
}

}  // namespace viz
