// Vector output of a figure (figure.h): the same layout and layers as the GL renderer's PNG,
// drawn as SVG (text as <text> elements) or PDF (cairo; embedded fonts, selectable text).
// The GL renderer stays the one raster path; this is an export backend of the same data.
#pragma once

#include <optional>
#include <string>

#include "viz/figure.h"

namespace viz {

enum class FigureFormat { png, svg, pdf };

// The format a path's extension names (.png, .svg, .pdf, any case); nullopt for any other.
std::optional<FigureFormat> figure_format_for(const std::string& path);

// The figure as an SVG document / PDF file (bytes). Throws std::runtime_error when the font
// cannot be read or cairo fails.
std::string figure_svg(const Figure& fig);
std::string figure_pdf(const Figure& fig);

// Writes the figure as `format` (svg or pdf) to `path` atomically.
void write_vector_figure(const std::string& path, const Figure& fig, FigureFormat format);

}  // namespace viz
