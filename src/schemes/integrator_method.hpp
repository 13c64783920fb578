#pragma once
// The integrators a scene names in `[integrator] method` (docs/integrators.md).
// verlet is the default and the only one the bed engine runs; arkode is the
// adaptive reference; the others are the fixed-step schemes of src/schemes/.
// Their names: schemes/integrator_names.hpp, in this order.

namespace impactdem {

enum class IntegratorMethod {
  verlet,
  arkode,
  euler,
  symplectic_euler,
  position_verlet,
  beeman,
  gear3,
  gear4,
  gear5,
  rk4,
  forest_ruth,
  omelyan
};

}  // namespace impactdem
