#pragma once
// Contact-law parameters (a "species" in MercuryDPM's words): constant per
// material pair, never per-contact state. Defaults are the paper's Table 1.
// Units: SI (N/m for stiffnesses, dimensionless gamma_n and mu).

namespace impactdem {

struct ContactParams {
  double kn = 1000.0;     // normal stiffness k_n [N/m]
  double ks = 1000.0;     // tangential (Cundall–Strack) stiffness k_s [N/m]
  double gamma_n = 0.6;   // hysteretic damping ratio γ_n, 0 ≤ γ_n < 1
  double mu = 0.1;        // Coulomb friction coefficient μ ≥ 0
};

}  // namespace impactdem
