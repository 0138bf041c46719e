#include "preview/gl/shapes_draw.h"

#include <GL/gl.h>
#include <GL/glu.h>

#include <Eigen/Geometry>
#include <cmath>

#include "preview/palette.h"

namespace preview {

namespace {
constexpr int kSlices = 20, kStacks = 12;  // smooth at classroom size, cheap for llvmpipe

void set_colour(const Rgb& c) {
  glColor3f(c[0], c[1], c[2]);
}

// A ghost's colour: toward white by `ghost`, and `1 − ghost` opaque.
void set_ghost_colour(const Rgb& c, float ghost) {
  const auto pale = [ghost](float v) { return v + (1.0f - v) * ghost; };
  glColor4f(pale(c[0]), pale(c[1]), pale(c[2]), 1.0f - ghost);
}
}  // namespace

ShapeMeshes::ShapeMeshes() {
  GLUquadric* quadric = gluNewQuadric();
  gluQuadricNormals(quadric, GLU_SMOOTH);
  sphere_list_ = glGenLists(4);
  cylinder_list_ = sphere_list_ + 1;
  // The onion skin's ghosts, pale and flat, need a quarter of the triangles (four ghosts of
  // full meshes took llvmpipe from 44 to 14 fps).
  for (const int coarse : {0, 2}) {
    const int slices = coarse ? kSlices / 2 : kSlices, stacks = coarse ? kStacks / 2 : kStacks;
    glNewList(sphere_list_ + coarse, GL_COMPILE);
    gluSphere(quadric, 1.0, slices, stacks);
    glEndList();
    glNewList(cylinder_list_ + coarse, GL_COMPILE);
    gluCylinder(quadric, 1.0, 1.0, 1.0, slices, 1);  // along +z, length 1, open ends
    glEndList();
  }
  gluDeleteQuadric(quadric);
}

ShapeMeshes::~ShapeMeshes() {
  glDeleteLists(sphere_list_, 4);
}

void ShapeMeshes::sphere(const walk::Vec3& center, double radius, bool coarse) const {
  glPushMatrix();
  glTranslated(center.x(), center.y(), center.z());
  glScaled(radius, radius, radius);
  glCallList(sphere_list_ + (coarse ? 2 : 0));
  glPopMatrix();
}

void ShapeMeshes::capsule(const walk::Vec3& a, const walk::Vec3& b, double radius,
                          bool coarse) const {
  sphere(a, radius, coarse);
  sphere(b, radius, coarse);
  const walk::Vec3 d = b - a;
  const double length = d.norm();
  if (length < 1e-9) return;
  // Rotate +z onto d: about z × d by the angle between them.
  const walk::Vec3 z(0, 0, 1);
  walk::Vec3 axis = z.cross(d);
  const double angle = std::atan2(axis.norm(), z.dot(d)) * 180.0 / M_PI;
  if (axis.norm() < 1e-12) axis = walk::Vec3(1, 0, 0);
  glPushMatrix();
  glTranslated(a.x(), a.y(), a.z());
  glRotated(angle, axis.x(), axis.y(), axis.z());
  glScaled(radius, radius, length);
  glCallList(cylinder_list_ + (coarse ? 2 : 0));
  glPopMatrix();
}

void ShapeMeshes::draw(walk::FigureKind figure, const walk::Shapes& shapes, bool lit,
                       float ghost) const {
  const auto colour = [&](walk::Material m) {
    if (ghost > 0) {
      set_ghost_colour(material_colour(figure, m), ghost);
    } else {
      set_colour(material_colour(figure, m));
    }
  };
  if (ghost > 0) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  }
  if (lit) {
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    const GLfloat specular[] = {0.35f, 0.35f, 0.35f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    glEnable(GL_NORMALIZE);  // the cylinders are scaled unevenly
  }
  for (const walk::Capsule& c : shapes.capsules) {
    colour(c.material);
    capsule(c.a, c.b, c.radius, ghost > 0);
  }
  for (const walk::Sphere& s : shapes.spheres) {
    colour(s.material);
    sphere(s.center, s.radius, ghost > 0);
  }
  if (ghost > 0) glDisable(GL_BLEND);
  glDisable(GL_LIGHTING);
  glDisable(GL_COLOR_MATERIAL);
}

void draw_ground(const SceneBox& box, double height) {
  const double margin = 0.6;
  const double x0 = std::floor(box.min.x() - margin), x1 = std::ceil(box.max.x() + margin);
  const double z0 = std::floor(box.min.z() - margin), z1 = std::ceil(box.max.z() + margin);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);  // the grid lines win the depth test against the plane
  set_colour(colours::kGround);
  glBegin(GL_QUADS);
  glVertex3d(x0, height, z0);
  glVertex3d(x0, height, z1);
  glVertex3d(x1, height, z1);
  glVertex3d(x1, height, z0);
  glEnd();
  glDisable(GL_POLYGON_OFFSET_FILL);
  const int lines_x = static_cast<int>(std::lround((x1 - x0) * 10));
  const int lines_z = static_cast<int>(std::lround((z1 - z0) * 10));
  for (const bool major : {false, true}) {
    glLineWidth(major ? 2.5f : 1.0f);
    set_colour(major ? colours::kGridMajor : colours::kGridMinor);
    glBegin(GL_LINES);
    for (int i = 0; i <= lines_x; ++i) {
      if ((i % 10 == 0) != major) continue;
      glVertex3d(x0 + i * 0.1, height, z0);
      glVertex3d(x0 + i * 0.1, height, z1);
    }
    for (int i = 0; i <= lines_z; ++i) {
      if ((i % 10 == 0) != major) continue;
      glVertex3d(x0, height, z0 + i * 0.1);
      glVertex3d(x1, height, z0 + i * 0.1);
    }
    glEnd();
  }
}

void set_lights() {
  glEnable(GL_LIGHT0);
  glEnable(GL_LIGHT1);
  // A key light from the front-right and above, and a dimmer fill from the back-left.
  const GLfloat key_position[] = {0.6f, 1.0f, 0.8f, 0.0f};
  const GLfloat key_colour[] = {0.85f, 0.85f, 0.80f, 1.0f};
  const GLfloat fill_position[] = {-0.7f, 0.4f, -0.6f, 0.0f};
  const GLfloat fill_colour[] = {0.30f, 0.32f, 0.38f, 1.0f};
  const GLfloat ambient[] = {0.28f, 0.28f, 0.30f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, key_position);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, key_colour);
  glLightfv(GL_LIGHT0, GL_SPECULAR, key_colour);
  glLightfv(GL_LIGHT1, GL_POSITION, fill_position);
  glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_colour);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
}

}  // namespace preview
