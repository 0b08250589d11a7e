// Figure 8 of the report, drawn by gnuplot: the report's damping ratio sigma/|omega| against
// speed for every oscillating mode (top), frequency in Hz (bottom), the zero line, the
// critical speed marked, ft/s below and mph above; one colour per physical mode, its twin in
// the other truck dashed, one legend naming each once. The script (OUT.png.gp) and its data
// (OUT.png.dat) are written next to the picture so an engineer can restyle and re-render.
#pragma once

#include <string>

#include "hunt/result.hpp"

namespace dynalist::hunt {

struct PlotFiles {
  std::string image_path;   // OUT.png or OUT.svg
  std::string script_path;  // OUT.png.gp (the picture's whole name: OUT.svg's do not collide)
  std::string data_path;    // OUT.png.dat
  std::string script;       // contents; refers to the data and the image by file name
  std::string data;
};

// Throws std::invalid_argument unless image_path ends in .png or .svg.
PlotFiles make_plot(const HuntResult& r, const std::string& image_path);

// Writes the script and the data (io::write_file; io::FileError on a failure).
void write_plot_files(const PlotFiles& p);

enum class RenderStatus { rendered, gnuplot_missing, gnuplot_failed };

// Runs `gnuplot OUT.gp` in the directory of the files.
RenderStatus render_plot(const PlotFiles& p, std::string& why);

}  // namespace dynalist::hunt
