// The orbit camera and the two fixed views of the seed's figures: the side view (y–x,
// looking at the walker's right side) and the front view (y–z). One place computes the
// matrices, so what is drawn and what --print-joints reports can never disagree.
#pragma once

#include <glm/glm.hpp>

#include "preview/session.h"
#include "solver/base/enum_names.h"

namespace preview {

enum class ViewMode { Orbit, Side, Front };
inline constexpr walk::EnumTable<ViewMode, 3> kViewNames{{
    {ViewMode::Orbit, "orbit"},
    {ViewMode::Side, "side"},
    {ViewMode::Front, "front"},
}};
const char* view_name(ViewMode mode);

struct Camera {
  ViewMode mode = ViewMode::Side;  // the class's view: orthographic, the seed's figures
  double yaw = 0.45;    // orbit: about y, from the +z (right-side) direction toward +x, rad
  double pitch = 0.22;  // orbit: above the horizon, rad
  double zoom = 1.0;    // > 1 is closer

  void reset() { *this = Camera{mode}; }  // the view stays; the orbit and zoom go back
  void orbit(double dyaw, double dpitch);
  void zoom_by(double factor);
};

// A viewport in window pixels (origin bottom-left, as OpenGL has it).
struct Viewport {
  int x = 0, y = 0, width = 1, height = 1;
};

struct ViewMatrices {
  glm::dmat4 view, projection;
};

// The matrices that show `box` in a viewport of this aspect (width / height).
// In the side view `ground_room` of the viewport's height is kept free under the box, for
// the ruler and the footprints.
ViewMatrices view_matrices(const Camera& camera, const SceneBox& box, double aspect,
                           double ground_room = 0);

// A world point in window pixels with the origin at the top-left (as PNGs are stored).
glm::dvec2 project_to_pixel(const ViewMatrices& matrices, const Viewport& viewport,
                            int window_height, const walk::Vec3& point);

}  // namespace preview
