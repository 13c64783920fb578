#include "io/gnuplot.hpp"

#include <cstdlib>
#include <iostream>

#include "io/output_dir.hpp"

namespace impactdem {

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

std::string gnuplot_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '_' || c == '^' || c == '{' || c == '}' || c == '@' || c == '&') out += '\\';
    if (c == '\'') out += '\'';  // '' is a quote inside single quotes
    out += c;
  }
  return out;
}

namespace {
std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

// gnuplot draws into a temporary (temporary_beside), renamed over NAME.png
// once it has finished: a kill or a failure mid-plot never leaves a
// half-drawn NAME.png, and the previous one stays until then.
bool render_png(const std::filesystem::path& dir, const std::string& name, const std::string& body,
                int width, int height) {
  const std::filesystem::path tmp = temporary_beside(dir / (name + ".png"));
  const std::string script = "set terminal pngcairo size " + std::to_string(width) + "," +
                             std::to_string(height) + " font 'Sans,11'\nset output '" + tmp.filename().string() +
                             "'\n" + body + "\nunset output\n";
  write_file_atomic(dir / (name + ".gp"), script);
  const std::string cmd = "cd " + shell_quote(dir.string()) + " && gnuplot " + shell_quote(name + ".gp") +
                          " 2>" + shell_quote(name + ".gp.log");
  if (std::system(cmd.c_str()) != 0) {
    std::filesystem::remove(tmp);
    std::cerr << "impactdem: warning: gnuplot failed on " << (dir / (name + ".gp")).string() << " (see "
              << name << ".gp.log)\n";
    return false;
  }
  rename_durably(tmp, dir / (name + ".png"));
  std::filesystem::remove(dir / (name + ".gp.log"));
  return true;
}

}  // namespace impactdem
