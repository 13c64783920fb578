#include "engine/bed_state.hpp"

#include "engine/huge_pages.hpp"

namespace impactdem::bed {
namespace {

template <class T>
void permute_array(std::vector<T>& a, const std::vector<Index>& order, int threads) {
  if (a.empty()) return;
  std::vector<T> out;
  reserve_huge(out, a.size());  // a new buffer: huge pages before its first touch
  out.resize(a.size());
  const Index n = static_cast<Index>(order.size());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (Index k = 0; k < n; ++k) out[k] = a[order[k]];
  a.swap(out);
}

template <class T>
std::size_t held(const std::vector<T>& a) {
  return a.capacity() * sizeof(T);
}

}  // namespace

void BedState::resize(Index n) {
  id.resize(n);
  x.resize(n, Vec3::Zero());
  v.resize(n, Vec3::Zero());
  w.resize(n, Vec3::Zero());
  f.resize(n, Vec3::Zero());
  t.resize(n, Vec3::Zero());
  radius.resize(n, 0.0);
  mass.resize(n, 0.0);
  inertia.resize(n, 0.0);
  x_ref.resize(n, Vec3::Zero());
  floor_spring.resize(n, Vec3::Zero());
  lid_spring.resize(n, Vec3::Zero());
  floor_touch.resize(n, 0);
  lid_touch.resize(n, 0);
  kick_v.resize(n, 0.0);
  kick_w.resize(n, 0.0);
  index_of_id.resize(n, 0);
}

void BedState::permute(const std::vector<Index>& order, int threads) {
  permute_array(id, order, threads);
  permute_array(x, order, threads);
  permute_array(v, order, threads);
  permute_array(w, order, threads);
  permute_array(f, order, threads);
  permute_array(t, order, threads);
  permute_array(radius, order, threads);
  permute_array(mass, order, threads);
  permute_array(inertia, order, threads);
  permute_array(x_ref, order, threads);
  permute_array(floor_spring, order, threads);
  permute_array(lid_spring, order, threads);
  permute_array(floor_touch, order, threads);
  permute_array(lid_touch, order, threads);
  permute_array(floor_max_overlap, order, threads);  // (empty unless the law keeps ξ_m)
  permute_array(lid_max_overlap, order, threads);
  permute_array(kick_v, order, threads);
  permute_array(kick_w, order, threads);
  update_index_of_id();
}

void BedState::prefer_huge_pages() {
  rehome_huge(id);
  for (auto* a : {&x, &v, &w, &f, &t, &x_ref, &floor_spring, &lid_spring}) rehome_huge(*a);
  for (auto* a : {&radius, &mass, &inertia, &kick_v, &kick_w, &floor_max_overlap, &lid_max_overlap}) rehome_huge(*a);
  rehome_huge(floor_touch);
  rehome_huge(lid_touch);
  rehome_huge(index_of_id);
}

void BedState::set_time_step(double dt) {
  const Index n = size();
  kick_v.resize(n);
  kick_w.resize(n);
  for (Index i = 0; i < n; ++i) {
    // Δt/(2m), Δt/(2I): the half-kick factors of velocity Verlet
    kick_v[i] = 0.5 * dt / mass[i];
    kick_w[i] = 0.5 * dt / inertia[i];
  }
}

void BedState::update_index_of_id() {
  const Index n = size();
  index_of_id.resize(n);
  for (Index i = 0; i < n; ++i) index_of_id[id[i]] = i;
}

std::size_t BedState::bytes() const {
  return held(id) + held(x) + held(v) + held(w) + held(f) + held(t) + held(radius) + held(mass) +
         held(inertia) + held(x_ref) + held(floor_spring) + held(lid_spring) + held(floor_touch) +
         held(lid_touch) + held(floor_max_overlap) + held(lid_max_overlap) + held(kick_v) + held(kick_w) + held(index_of_id);
}

}  // namespace impactdem::bed
