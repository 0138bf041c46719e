// Draws walk::Shapes with OpenGL's fixed pipeline: spheres and capsules, lit and smooth
// (or flat, in exact material colours, for tests), and the ground with its grid.
#pragma once

#include "preview/session.h"
#include "solver/model/shapes.h"

namespace preview {

// The tessellated unit sphere and cylinder, built once in display lists.
class ShapeMeshes {
 public:
  ShapeMeshes();
  ~ShapeMeshes();
  ShapeMeshes(const ShapeMeshes&) = delete;
  ShapeMeshes& operator=(const ShapeMeshes&) = delete;

  // `ghost` > 0: an onion-skin pose, its colours that much paler and drawn translucent,
  // with coarser meshes.
  void draw(walk::FigureKind figure, const walk::Shapes& shapes, bool lit,
            float ghost = 0.0f) const;

 private:
  void sphere(const walk::Vec3& center, double radius, bool coarse) const;
  void capsule(const walk::Vec3& a, const walk::Vec3& b, double radius, bool coarse) const;
  unsigned sphere_list_ = 0, cylinder_list_ = 0;
};

// The ground under the scene box: a plane with 0.1 m and 1 m grid lines.
void draw_ground(const SceneBox& box, double height);

// Lights fixed to the world, so shading stays put while the camera orbits.
void set_lights();

}  // namespace preview
