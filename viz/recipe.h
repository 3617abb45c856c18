// A figure recipe: the JSON file that makes a paper's figure set reproducible from one
// `spatiallidar render --ids FILE --recipe R` command (kind, size, extent, colormaps,
// per-sample or shared normalisation, top-k masking, layers, titles, file names).
//
// {
//   "figure": "composite",            // scene | qa | scores | alpha | beta | composite
//   "size": 1024,                     // or "width" / "height"
//   "extent_m": 0,                    // half-width of the view, 0 = the kind's default
//   "colormap": "viridis",            // points: viridis | cividis | turbo | magma | greys
//   "score_colormap": "turbo",        // a_i, alpha_j, beta_i
//   "coloring": "height",             // or "intensity"
//   "normalisation": "per_sample",    // or "shared": one range per quantity over the batch
//   "ranges": {"points": [-2, 3], "a_i": [-1, 2], "alpha": [0, 1], "beta": [0, 0.2]},
//   "top_k": {"mask": 0, "label": 5},
//   "point_size_px": 0,
//   "layers": {"points": true, "boxes": true, "box_labels": false, "range_rings": true,
//              "ego": true, "relations": true, "prediction": true, "hit_rings": true,
//              "proposals": true, "n_ref": true,
//              "legend": true, "colorbar": true, "scale_bar": true, "axes": true},
//   "title": "{question}",            // {id} {sample} {question} {figure} are replaced
//   "out": "{id}_{figure}.png"        // batch file name inside --out DIR ('/' -> '_')
// }
// Every key is optional; an unknown key or a wrong type is an error naming the key.
#pragma once

#include <string>

#include "viz/figure_builders.h"

namespace viz {

enum class Normalisation { per_sample, shared };

struct Recipe {
  FigureKind kind = FigureKind::scene;
  bool kind_set = false;
  FigureOptions options;
  Normalisation normalisation = Normalisation::per_sample;
  std::string title_template;  // "" = the kind's own title
  std::string out_template = "{id}_{figure}.png";
};

// Parses a recipe file; throws std::runtime_error "<path>: <key>: <what was expected>".
Recipe read_recipe(const std::string& path);
Recipe parse_recipe(const std::string& json_text, const std::string& where);

// Replaces {id}, {sample}, {question}, {figure} in `tmpl`.
std::string expand_template(const std::string& tmpl, const std::string& id, const std::string& sample,
                            const std::string& question, const std::string& figure);

// `s` with every character outside [A-Za-z0-9._-] replaced by '_' (a file name).
std::string safe_file_name(const std::string& s);

}  // namespace viz
