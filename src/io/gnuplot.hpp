#pragma once
// Plots through gnuplot (Debian gnuplot-nox, pngcairo terminal). The script
// and its data files are kept beside the PNG so every figure can be redrawn.
#include <filesystem>
#include <string>

namespace impactdem {

bool gnuplot_available();

// `text` for a single-quoted gnuplot string in enhanced mode: _ ^ { } @ & escaped.
std::string gnuplot_text(const std::string& text);

// Writes DIR/NAME.gp (prefixed with the PNG terminal and output lines) and
// runs gnuplot in DIR. Returns false (and says why on stderr) if it failed.
bool render_png(const std::filesystem::path& dir, const std::string& name, const std::string& body,
                int width = 900, int height = 600);

}  // namespace impactdem
