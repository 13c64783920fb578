#pragma once
// Who wrote a file: the build identity (provenance, checkpoints, bench.json)
// and the build options that change the numbers a run computes, which decide
// whether a checkpoint may be resumed by another build (docs/reliability.md,
// "Checkpoints across builds").
#include <string>

namespace impactdem {

// `git describe --always --dirty --tags` of the source tree when this binary
// was built ("unknown" outside a git checkout); generated at every build by
// cmake/git_describe.cmake.
const char* git_describe();

// "impactdem <version> (<git describe>; <compiler>; <flags>)": any rebuild
// changes it (a new commit, another compiler, other flags).
std::string build_identity();

// The floating-point model this build computes with, as "key=value" words
// in a fixed order, e.g. "fast_math=0 ... mul_add=separate". Two builds with
// the same words evaluate every expression of the same source with the same
// IEEE-754 roundings; the list and why each entry is on it (and why the ISA,
// the pair kernel and the compiler are not): docs/reliability.md.
std::string physics_build_options();

}  // namespace impactdem
