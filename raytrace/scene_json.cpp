#include "scene_json.h"

#include <iomanip>
#include <sstream>

namespace walk::rt {

namespace {

// A tiny writer: objects and arrays with commas handled, numbers to float precision.
class Json {
 public:
  std::string str() const { return out_.str(); }
  Json& key(const char* k) {
    comma();
    out_ << '"' << k << "\":";
    fresh_ = true;
    return *this;
  }
  Json& open(char bracket) {
    comma();
    out_ << bracket;
    fresh_ = true;
    return *this;
  }
  Json& close(char bracket) {
    out_ << bracket;
    fresh_ = false;
    return *this;
  }
  Json& number(double v) {
    comma();
    out_ << std::setprecision(9) << v;
    return *this;
  }
  Json& string(const std::string& s) {
    comma();
    out_ << '"' << s << '"';
    return *this;
  }
  Json& boolean(bool b) {
    comma();
    out_ << (b ? "true" : "false");
    return *this;
  }
  Json& null() {
    comma();
    out_ << "null";
    return *this;
  }
  Json& vec(const Vec3f& v) {
    open('[');
    number(v.x).number(v.y).number(v.z);
    return close(']');
  }

 private:
  void comma() {
    if (!fresh_) out_ << ',';
    fresh_ = false;
  }
  std::ostringstream out_;
  bool fresh_ = true;
};

const char* kind_name(BsdfKind k) {
  switch (k) {
    case BsdfKind::Diffuse:
      return "diffuse";
    case BsdfKind::Plastic:
      return "rough_plastic";
    case BsdfKind::Metal:
      return "rough_metal";
  }
  return "?";
}

}  // namespace

std::string scene_to_json(const SceneDesc& s, int width, int height) {
  Json j;
  j.open('{');
  j.key("schema").string("walk-render-scene/1");
  j.key("image").open('{').key("width").number(width).key("height").number(height).close('}');
  const CameraDesc& c = s.camera;
  j.key("camera").open('{');
  j.key("eye").vec(c.eye).key("target").vec(c.target).key("up").vec(c.up);
  j.key("vfov_degrees").number(c.vfov_degrees).key("aperture_radius").number(c.aperture_radius);
  j.key("focus_distance").number(c.focus_distance).close('}');
  j.key("materials").open('[');
  for (const MaterialDesc& m : s.materials) {
    j.open('{').key("name").string(m.name).key("kind").string(kind_name(m.kind));
    j.key("color").vec(m.color).key("roughness").number(m.roughness).close('}');
  }
  j.close(']');
  j.key("time_steps").open('[');
  for (const PoseDesc& pose : s.poses) {
    j.open('{').key("spheres").open('[');
    for (const SphereDesc& p : pose.spheres) {
      j.open('{').key("center").vec(p.center).key("radius").number(p.radius);
      j.key("material").number(p.material).key("part").number(p.part).close('}');
    }
    j.close(']').key("capsules").open('[');
    for (const CapsuleDesc& p : pose.capsules) {
      j.open('{').key("a").vec(p.a).key("b").vec(p.b).key("radius").number(p.radius);
      j.key("material").number(p.material).key("part").number(p.part).close('}');
    }
    j.close(']').close('}');
  }
  j.close(']');
  const GroundDesc& g = s.ground;
  j.key("ground").open('{').key("enabled").boolean(g.enabled).key("height").number(g.height);
  j.key("checker_size").number(g.checker_size).key("material_a").number(g.material_a);
  j.key("material_b").number(g.material_b).key("footprint_tint").vec(g.footprint_tint);
  j.key("footprints").open('[');
  for (const Footprint& f : g.footprints) {
    j.open('{').key("x").number(f.x).key("z").number(f.z).key("radius").number(f.radius).close('}');
  }
  j.close(']').close('}');
  j.key("sky").open('{').key("kind").string(sky_name(s.sky.kind));
  j.key("uniform").vec(s.sky.uniform).key("zenith").vec(s.sky.zenith);
  j.key("horizon").vec(s.sky.horizon).key("below").vec(s.sky.below);
  j.key("turbidity").number(s.sky.turbidity).key("sun_direction").vec(s.sky.sun_direction);
  j.key("scale").number(s.sky.scale).close('}');
  j.key("sun");
  if (s.sun) {
    j.open('{').key("direction").vec(s.sun->direction);
    j.key("angular_radius").number(s.sun->angular_radius).key("irradiance").vec(s.sun->irradiance);
    j.close('}');
  } else {
    j.null();
  }
  j.key("rect_lights").open('[');
  for (const RectLight& r : s.rect_lights) {
    j.open('{').key("corner").vec(r.corner).key("edge_u").vec(r.edge_u);
    j.key("edge_v").vec(r.edge_v).key("radiance").vec(r.radiance).close('}');
  }
  j.close(']');
  j.close('}');
  return j.str() + "\n";
}

}  // namespace walk::rt
