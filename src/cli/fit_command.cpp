// impactdem fit DIR [-o OUT]: GSL fits and the report over every finished
// impact run under DIR (DIR/runs/*, or a merged directory of run folders).
#include <algorithm>
#include <iostream>

#include "cli/commands.hpp"
#include "study/study_report.hpp"

namespace impactdem::cli {

void add_fit_command(CLI::App& app) {
  struct Args {
    std::string dir, out;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand("fit", "Fits (depth vs mass, vs 1/ρ, Katsuragi–Durian) and the report");
  c->add_option("dir", a->dir, "Sweep or merged directory of impact runs")->required()->check(CLI::ExistingDirectory);
  c->add_option("-o,--output", a->out, "Where fits.json and report.md go (default: DIR)");
  c->callback([a] {
    ReportInputs in = report_inputs(a->dir);
    if (!a->out.empty()) in.out_dir = a->out;
    if (in.runs.empty())
      throw std::runtime_error(a->dir + ": no finished impact runs here (looked in DIR, DIR/*, DIR/runs/*)");
    const auto unchecked = std::count_if(in.runs.begin(), in.runs.end(), [](const auto& r) { return !r.checked; });
    if (unchecked > 0)
      std::cerr << "fit: " << unchecked << " of the runs have no run.json (made by an older impactdem): their summary "
                << "and series are read unchecked\n";
    write_study_report(in);
    std::cerr << "fit: " << in.runs.size() << " runs → " << (std::filesystem::path(in.out_dir) / "report.md").string()
              << ", fits.json\n";
  });
}

}  // namespace impactdem::cli
