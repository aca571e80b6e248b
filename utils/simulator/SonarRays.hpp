// The sonar's ray casts (§6.15), as mj_ray gives them but cheaper (issue 15's match speed).
//
// mj_ray looks at every geom of the model for every ray: the ~90 visual-only ones (paint,
// bands' groups aside), the far side of the field and all. The sonar casts 15 rays a side, each
// up to 8 times (it steps through its own robot's shell and the carpet), for every robot every
// 100 ms: 3.6 % of the simulator thread in a perfect-perception match. SonarRays keeps the geoms
// mj_ray would look at for the sonar's groups (its own filter: visible, in a chosen group or a
// plane, as MuJoCo 2.2 does not filter planes by group), in mj_ray's order, and casts against
// them with mju_rayGeom as mj_ray does, so the nearest hit and its distance are mj_ray's bit for
// bit (SonarRays.CastIsMjRay compares them). near() narrows them to those a ray from a point can
// meet within a reach: an echo beyond the sonar's range is no echo (sonarEchoes), so a geom that
// far changes nothing the sonar reports (SonarRays.SonarReadsAsWithMjRay).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

namespace sim {

class SonarRays {
 public:
  // The geoms mj_ray(m, d, ., ., groups, flg_static = 1, bodyexclude = -1, .) looks at. Throws
  // std::invalid_argument if the model has a mesh or height field (cast() does not do those).
  SonarRays(const mjModel* m, const std::array<mjtByte, mjNGROUP>& groups);

  // Of those, the ones within `reach` (m) of `from` (their bounding spheres; planes always),
  // written to `out` (cleared first; kept by the caller so nothing is allocated per cast).
  void near(const mjData* d, const mjtNum from[3], double reach, std::vector<int>& out) const;
  const std::vector<int>& all() const { return geoms_; }

  // mj_ray over `geoms` only (ascending, as all() and near() give them): the distance along
  // `dir` to the nearest surface, or -1 with `geom` -1.
  mjtNum cast(const mjData* d, const std::vector<int>& geoms, const mjtNum from[3], const mjtNum dir[3],
              int* geom) const;

 private:
  const mjModel* m_;
  std::vector<int> geoms_;
};

}  // namespace sim
