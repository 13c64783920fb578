// render_png (io/gnuplot.hpp): the PNG appears whole under its name, in an
// absolute or a relative directory, and leaves no temporary or script log.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/gnuplot.hpp"

namespace fs = std::filesystem;

TEST(Gnuplot, RendersIntoAbsoluteAndRelativeDirectories) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path base = fs::temp_directory_path() / ("impactdem_gnuplot_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base / "abs");
  fs::create_directories(base / "rel" / "sub");
  const fs::path cwd = fs::current_path();
  ASSERT_TRUE(impactdem::render_png(base / "abs", "p", "plot x", 200, 150));
  fs::current_path(base / "rel");
  const bool relative = impactdem::render_png("sub", "p", "plot x", 200, 150);
  fs::current_path(cwd);
  EXPECT_TRUE(relative);
  for (const fs::path d : {base / "abs", base / "rel" / "sub"}) {
    SCOPED_TRACE(d.string());
    EXPECT_GT(fs::file_size(d / "p.png"), 100u);
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string n = e.path().filename().string();
      EXPECT_TRUE(n == "p.png" || n == "p.gp") << "left behind: " << n;
    }
  }
  fs::remove_all(base);
}
