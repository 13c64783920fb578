#include "scene/lammps_data.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <iterator>
#include <string>

#include "provenance/fnv1a.hpp"

namespace impactdem {
namespace {

struct Reader {
  std::filesystem::path path;
  int line = 0;
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path.string() + ":" + std::to_string(line) + ": " + what);
  }
};

// The line without its comment and surrounding blanks.
std::string stripped(std::string s) {
  if (const auto hash = s.find('#'); hash != std::string::npos) s.erase(hash);
  const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> w;
  for (std::string t; in >> t;) w.push_back(t);
  return w;
}

double number(const Reader& r, const std::string& t) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(t, &used);
  } catch (const std::exception&) {
    r.fail("\"" + t + "\" is not a number");
  }
  if (used != t.size() || !std::isfinite(v)) r.fail("\"" + t + "\" is not a finite number");
  return v;
}

long integer(const Reader& r, const std::string& t) {
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(t, &used);
  } catch (const std::exception&) {
    r.fail("\"" + t + "\" is not an integer");
  }
  if (used != t.size()) r.fail("\"" + t + "\" is not an integer");
  return v;
}

// A header line: "N atoms", "K atom types", "lo hi xlo xhi" …; false when it is none.
bool header_line(const Reader& r, const std::vector<std::string>& w, LammpsData& d, long& atoms) {
  if (w.size() == 2 && w[1] == "atoms") return atoms = integer(r, w[0]), true;
  if (w.size() == 3 && w[1] == "atom" && w[2] == "types") return d.atom_types = static_cast<int>(integer(r, w[0])), true;
  static const char* axes[3][2] = {{"xlo", "xhi"}, {"ylo", "yhi"}, {"zlo", "zhi"}};
  for (int a = 0; a < 3; ++a)
    if (w.size() == 4 && w[2] == axes[a][0] && w[3] == axes[a][1]) {
      d.lo[a] = number(r, w[0]);
      d.hi[a] = number(r, w[1]);
      if (!(d.hi[a] > d.lo[a])) r.fail(std::string(axes[a][1]) + " must exceed " + axes[a][0]);
      return true;
    }
  return false;
}

LammpsAtom atom_line(const Reader& r, const std::vector<std::string>& w, const LammpsData& d) {
  if (w.size() != 7 && w.size() != 10)
    r.fail("an Atoms # sphere line is: id type diameter density x y z [ix iy iz] (" + std::to_string(w.size()) +
           " words here)");
  LammpsAtom a;
  a.id = integer(r, w[0]);
  a.type = static_cast<int>(integer(r, w[1]));
  a.diameter = number(r, w[2]);
  a.density = number(r, w[3]);
  a.x = Vec3(number(r, w[4]), number(r, w[5]), number(r, w[6]));
  if (a.type < 1 || a.type > d.atom_types || a.type > 2)
    r.fail("atom " + w[0] + ": type " + w[1] + " (1: a grain, 2: the projectile, within the header's atom types)");
  if (!(a.diameter > 0.0) || !(a.density > 0.0)) r.fail("atom " + w[0] + ": diameter and density must be > 0");
  if (a.x.z() < d.lo[2] || a.x.z() > d.hi[2]) r.fail("atom " + w[0] + ": z outside [zlo, zhi]");
  return a;
}

}  // namespace

LammpsData read_lammps_data(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  Reader r{path};
  if (!file) r.fail("cannot read the file");
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::istringstream in(bytes);
  LammpsData d;
  d.hash = fnv1a(bytes.data(), bytes.size());
  long atoms = -1;
  std::string raw, section;
  std::map<long, std::size_t> index;  // id → position in d.atoms
  std::size_t velocities = 0;
  std::getline(in, raw);  // the title line
  ++r.line;
  while (std::getline(in, raw)) {
    ++r.line;
    const std::string s = stripped(raw);
    if (s.empty()) continue;
    const auto w = words(s);
    if (s == "Atoms" || s == "Velocities") {
      section = s;
      if (section == "Atoms" && raw.find("sphere") == std::string::npos && raw.find('#') != std::string::npos)
        r.fail("Atoms of another atom style: \"" + raw + "\" (atom_style sphere is read)");
      if (section == "Velocities" && d.atoms.empty()) r.fail("Velocities before Atoms");
      if (section == "Velocities") d.has_velocities = true;
      continue;
    }
    if (section.empty()) {
      if (!header_line(r, w, d, atoms)) r.fail("not a header line of an atom_style sphere data file: \"" + s + "\"");
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(s[0]))) r.fail("section \"" + s + "\": only Atoms and Velocities are read");
    if (section == "Atoms") {
      const LammpsAtom a = atom_line(r, w, d);
      if (!index.emplace(a.id, d.atoms.size()).second) r.fail("atom id " + w[0] + " appears twice");
      d.atoms.push_back(a);
    } else {
      if (w.size() != 7) r.fail("a Velocities line is: id vx vy vz wx wy wz");
      const auto it = index.find(integer(r, w[0]));
      if (it == index.end()) r.fail("velocity of atom " + w[0] + ", which is not in Atoms");
      LammpsAtom& a = d.atoms[it->second];
      a.v = Vec3(number(r, w[1]), number(r, w[2]), number(r, w[3]));
      a.w = Vec3(number(r, w[4]), number(r, w[5]), number(r, w[6]));
      ++velocities;
    }
  }
  if (atoms < 0) r.fail("no \"N atoms\" line in the header");
  if (static_cast<long>(d.atoms.size()) != atoms)
    r.fail("the header says " + std::to_string(atoms) + " atoms, Atoms has " + std::to_string(d.atoms.size()));
  if (d.has_velocities && velocities != d.atoms.size())
    r.fail("Velocities has " + std::to_string(velocities) + " lines for " + std::to_string(d.atoms.size()) + " atoms");
  if (std::count_if(d.atoms.begin(), d.atoms.end(), [](const LammpsAtom& a) { return a.type == 2; }) > 1)
    r.fail("more than one atom of type 2 (the projectile)");
  std::sort(d.atoms.begin(), d.atoms.end(), [](const LammpsAtom& a, const LammpsAtom& b) { return a.id < b.id; });
  return d;
}

}  // namespace impactdem
