#include "ftsim/environment/mesh_fields.hpp"

namespace ftsim {

MeshBathymetry::MeshBathymetry(std::shared_ptr<const MeshData> d) : d_(std::move(d)) {
  if (!d_->has_bed()) throw InputError({d_->file, 0, ""}, "the mesh file has no bed levels");
}

BedQuery MeshBathymetry::bed(double x, double y) const {
  const MeshHit h = d_->mesh->locate(x, y);
  if (!h.inside) return {false, 0.0};
  return {true, h.interpolate(d_->bed.data())};
}

MeshWaterLevel::MeshWaterLevel(std::shared_ptr<const MeshData> d) : d_(std::move(d)) {
  if (!d_->has_level()) throw InputError({d_->file, 0, ""}, "the mesh file has no water levels");
}

LevelQuery MeshWaterLevel::at(double t_abs, double x, double y) const {
  const MeshHit h = d_->mesh->locate(x, y);
  if (!h.inside) return {false, 0.0};
  std::size_t k;
  double w;
  d_->bracket(t_abs, k, w);
  double v = (1 - w) * h.interpolate(d_->level[k].data());
  if (w > 0) v += w * h.interpolate(d_->level[k + 1].data());
  return {true, v};
}

MeshCurrent::MeshCurrent(std::shared_ptr<const MeshData> d, double epoch)
    : d_(std::move(d)), epoch_(epoch) {
  if (!d_->has_current()) throw InputError({d_->file, 0, ""}, "the mesh file has no currents");
}

CurrentQuery MeshCurrent::at(double t, double x, double y) const {
  CurrentQuery q;
  const MeshHit h = d_->mesh->locate(x, y);
  if (!h.inside) return q;
  std::size_t k;
  double w;
  d_->bracket(epoch_ + t, k, w);
  const std::size_t k1 = d_->times.size() > 1 ? k + 1 : k;
  const double* un[2] = {d_->u_north[k].data(), d_->u_north[k1].data()};
  const double* ve[2] = {d_->v_east[k].data(), d_->v_east[k1].data()};
  const double n0 = h.interpolate(un[0]), n1 = h.interpolate(un[1]);
  const double e0 = h.interpolate(ve[0]), e1 = h.interpolate(ve[1]);
  q.velocity = Vec3((1 - w) * n0 + w * n1, (1 - w) * e0 + w * e1, 0.0);
  if (d_->times.size() > 1) {
    const double dt = d_->times[k + 1] - d_->times[k];
    q.dvdt = Vec3((n1 - n0) / dt, (e1 - e0) / dt, 0.0);
  }
  std::array<double, 3> gx, gy;
  d_->mesh->weight_gradients(h.triangle, gx, gy);
  for (int i = 0; i < 3; ++i) {
    const auto n = static_cast<std::size_t>(h.nodes[static_cast<std::size_t>(i)]);
    const double vn = (1 - w) * un[0][n] + w * un[1][n], v_e = (1 - w) * ve[0][n] + w * ve[1][n];
    q.gradient(0, 0) += vn * gx[static_cast<std::size_t>(i)];
    q.gradient(0, 1) += vn * gy[static_cast<std::size_t>(i)];
    q.gradient(1, 0) += v_e * gx[static_cast<std::size_t>(i)];
    q.gradient(1, 1) += v_e * gy[static_cast<std::size_t>(i)];
  }
  return q;
}

}  // namespace ftsim
