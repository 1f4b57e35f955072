#include "flapsim/geometry/body_drag.hpp"

#include "flapsim/core/error.hpp"

namespace flapsim::geometry {

Vec3 body_drag(const BodyDragParams& params, double rho, const Vec3& u_rel) {
  FLAPSIM_CHECK(params.cd_body >= 0.0 && params.frontal_area >= 0.0 && rho > 0.0,
                "body_drag needs C_D >= 0, S_b >= 0 and rho > 0");
  return 0.5 * rho * params.cd_body * params.frontal_area * u_rel.norm() * u_rel;  // eq. 5
}

}  // namespace flapsim::geometry
