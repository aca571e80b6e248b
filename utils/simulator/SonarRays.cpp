#include "SonarRays.hpp"

#include <algorithm>
#include <stdexcept>

namespace sim {

SonarRays::SonarRays(const mjModel* m, const std::array<mjtByte, mjNGROUP>& groups) : m_(m) {
  for (int g = 0; g < m->ngeom; ++g) {
    const int type = m->geom_type[g];
    if (type == mjGEOM_MESH || type == mjGEOM_HFIELD)
      throw std::invalid_argument("sonar rays: geom " + std::to_string(g) +
                                  " is a mesh or height field, which SonarRays::cast does not intersect");
    // mj_ray's filter with flg_static set and no body excluded: invisible geoms never, planes
    // always, the rest by group.
    const int mat = m->geom_matid[g];
    const float alpha = mat >= 0 ? m->mat_rgba[4 * mat + 3] : m->geom_rgba[4 * g + 3];
    if (alpha == 0) continue;
    const int group = std::clamp(m->geom_group[g], 0, mjNGROUP - 1);
    if (type == mjGEOM_PLANE || groups[group]) geoms_.push_back(g);
  }
}

void SonarRays::near(const mjData* d, const mjtNum from[3], double reach, std::vector<int>& out) const {
  out.clear();
  for (int g : geoms_) {
    const mjtNum r = m_->geom_rbound[g];
    if (r <= 0) {  // a plane: unbounded
      out.push_back(g);
      continue;
    }
    const mjtNum* c = d->geom_xpos + 3 * g;
    const mjtNum dx = c[0] - from[0], dy = c[1] - from[1], dz = c[2] - from[2];
    const mjtNum limit = reach + r;
    if (dx * dx + dy * dy + dz * dz <= limit * limit) out.push_back(g);
  }
}

mjtNum SonarRays::cast(const mjData* d, const std::vector<int>& geoms, const mjtNum from[3], const mjtNum dir[3],
                       int* geom) const {
  // mj_ray's loop (MuJoCo 2.2 engine_ray.c): the first strictly nearer hit wins.
  mjtNum dist = -1;
  *geom = -1;
  for (int g : geoms) {
    const mjtNum t =
        mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m_->geom_size + 3 * g, from, dir, m_->geom_type[g]);
    if (t >= 0 && (t < dist || dist < 0)) {
      dist = t;
      *geom = g;
    }
  }
  return dist;
}

}  // namespace sim
