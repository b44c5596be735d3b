#pragma once
// Writing figures: the SVG always, a PNG beside it where a converter from Debian's packages is installed
// (rsvg-convert, package librsvg2-bin). The converter is looked up on PATH at run time; it is never required.

#include <optional>
#include <string>
#include <vector>

#include "mmocap/report/svg.hpp"

namespace mmocap::report {

// Writes render(figure) to `path` atomically (docs/FORMATS.md: an existing file only with overwrite).
void write_svg(const svg::Figure& figure, const std::string& path, bool overwrite);

// The rsvg-convert program on PATH, or none.
std::optional<std::string> find_png_converter();

// `path` with its extension (if any) replaced by ".png".
std::string png_path_for(const std::string& svg_path);

// Converts an SVG file to a PNG at `dpi` (the figure's nominal size at that resolution) with `converter`,
// through a temporary beside it (create_temporary_beside) renamed onto the target. Throws InputError when the target exists (and !overwrite) or
// the converter fails.
void convert_svg_to_png(const std::string& converter, const std::string& svg_path, const std::string& png_path,
                        bool overwrite, int dpi = 300);

// The SVG and, where a converter is installed and `png` is asked for, the PNG beside it (png_path_for). Both
// targets are checked before either is written. Returns the paths written.
std::vector<std::string> write_figure_files(const svg::Figure& figure, const std::string& svg_path, bool overwrite,
                                            bool png = true);

}  // namespace mmocap::report
