#include "ftsim/environment/mesh_fields.hpp"

namespace ftsim {

namespace {
// A field's value at a hit: the cell's value (a field on faces) or the node values interpolated
// by the cell's rule.
double value(const MeshHit& h, const std::vector<double>& f, bool on_faces) {
  return on_faces ? f[static_cast<std::size_t>(h.cell)] : h.interpolate(f.data());
}
}  // namespace

std::string undated_message() {
  return "the file's frames have no date (a SELAFIN file without a date record): give "
         "reference_date=\"YYYY-MM-DDThh:mm:ssZ\" (the UTC time of its time 0), or "
         "--reference-date with ftsim mesh";
}

MeshBathymetry::MeshBathymetry(std::shared_ptr<const MeshData> d) : d_(std::move(d)) {
  if (!d_->has_bed()) throw InputError({d_->file, 0, ""}, "the mesh file has no bed levels");
}

BedQuery MeshBathymetry::bed(double x, double y) const {
  const MeshHit h = d_->mesh->locate(x, y);
  if (!h.inside) return {false, 0.0};
  return {true, value(h, d_->bed, d_->bed_on_faces)};
}

MeshWaterLevel::MeshWaterLevel(std::shared_ptr<const MeshData> d) : d_(std::move(d)) {
  if (!d_->has_level()) throw InputError({d_->file, 0, ""}, "the mesh file has no water levels");
  if (d_->undated) throw InputError({d_->file, 0, ""}, undated_message());
}

LevelQuery MeshWaterLevel::at(double t_abs, double x, double y) const {
  const MeshHit h = d_->mesh->locate(x, y);
  if (!h.inside) return {false, 0.0};
  std::size_t k;
  double w;
  d_->bracket(t_abs, k, w);
  double v = (1 - w) * value(h, d_->level[k], d_->level_on_faces);
  if (w > 0) v += w * value(h, d_->level[k + 1], d_->level_on_faces);
  return {true, v};
}

MeshCurrent::MeshCurrent(std::shared_ptr<const MeshData> d, double epoch)
    : d_(std::move(d)), epoch_(epoch) {
  if (!d_->has_current()) throw InputError({d_->file, 0, ""}, "the mesh file has no currents");
  if (d_->undated) throw InputError({d_->file, 0, ""}, undated_message());
}

CurrentQuery MeshCurrent::at(double t, double x, double y) const {
  CurrentQuery q;
  const MeshHit h = d_->mesh->locate(x, y);
  if (!h.inside) return q;
  std::size_t k;
  double w;
  d_->bracket(epoch_ + t, k, w);
  const std::size_t k1 = d_->times.size() > 1 ? k + 1 : k;
  const bool faces = d_->current_on_faces;
  const std::vector<double>* un[2] = {&d_->u_north[k], &d_->u_north[k1]};
  const std::vector<double>* ve[2] = {&d_->v_east[k], &d_->v_east[k1]};
  const double n0 = value(h, *un[0], faces), n1 = value(h, *un[1], faces);
  const double e0 = value(h, *ve[0], faces), e1 = value(h, *ve[1], faces);
  q.velocity = Vec3((1 - w) * n0 + w * n1, (1 - w) * e0 + w * e1, 0.0);
  if (d_->times.size() > 1) {
    const double dt = d_->times[k + 1] - d_->times[k];
    q.dvdt = Vec3((n1 - n0) / dt, (e1 - e0) / dt, 0.0);
  }
  if (!faces) {  // constant over a cell on faces: no gradient inside it
    double gx[2][2], gy[2][2];
    for (int j = 0; j < 2; ++j) {
      h.gradient(un[j]->data(), gx[0][j], gy[0][j]);
      h.gradient(ve[j]->data(), gx[1][j], gy[1][j]);
    }
    for (int c = 0; c < 2; ++c) {
      q.gradient(c, 0) = (1 - w) * gx[c][0] + w * gx[c][1];
      q.gradient(c, 1) = (1 - w) * gy[c][0] + w * gy[c][1];
    }
  }
  return q;
}

}  // namespace ftsim
