// Figure 8 of the report, drawn by gnuplot: damping ratio sigma/|omega| against speed for
// every tracked mode (top), frequency in Hz (bottom), the zero line, the critical speed
// marked, ft/s below and mph above, one legend of mode labels. The script (.gp) and its
// data (.dat) are written next to the picture so an engineer can restyle and re-render.
#pragma once

#include <string>

#include "hunt/result.hpp"

namespace dynalist::hunt {

struct PlotFiles {
  std::string image_path;   // OUT.png or OUT.svg
  std::string script_path;  // OUT.gp
  std::string data_path;    // OUT.dat
  std::string script;       // contents; refers to the data and the image by file name
  std::string data;
};

// Throws std::invalid_argument unless image_path ends in .png or .svg.
PlotFiles make_plot(const HuntResult& r, const std::string& image_path);

// Writes the script and the data. Returns false (and why) on an I/O failure.
bool write_plot_files(const PlotFiles& p, std::string& why);

enum class RenderStatus { rendered, gnuplot_missing, gnuplot_failed };

// Runs `gnuplot OUT.gp` in the directory of the files.
RenderStatus render_plot(const PlotFiles& p, std::string& why);

}  // namespace dynalist::hunt
