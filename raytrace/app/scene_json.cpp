#include "raytrace/app/scene_json.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unordered_map>

#include "raytrace/app/options.h"
#include "solver/base/enum_names.h"
#include "solver/base/input_error.h"
#include "solver/base/number_text.h"
#include "solver/io/json_layout.h"

namespace walk::rt {

namespace {

constexpr const char* kSchema = "walk-render-scene/1";

constexpr EnumTable<BsdfKind, 3> kBsdfKindNames{{
    {BsdfKind::Diffuse, "diffuse"},
    {BsdfKind::Plastic, "rough_plastic"},
    {BsdfKind::Metal, "rough_metal"},
}};
const char* kind_name(BsdfKind k) {
  return name_of(kBsdfKindNames, k);
}

// ---------------------------------------------------------------------------------------
// Writing: the scene as an nlohmann document, one material or primitive a line (so that the
// reader's line numbers mean something), every number to float precision.

using nlohmann::ordered_json;

// 9 significant digits read every float back bit for bit.
ordered_json number(double v) {
  return rounded_to_digits(v, 9);
}
ordered_json vec(const Vec3f& v) {
  return {number(v.x), number(v.y), number(v.z)};
}

const JsonLayout& scene_layout() {
  static const JsonLayout layout{
      {"", "/materials", "/time_steps", "/time_steps/*", "/time_steps/*/spheres",
       "/time_steps/*/capsules", "/ground/footprints", "/rect_lights"},
      {},
      false};
  return layout;
}

}  // namespace

std::string scene_to_json(const SceneDesc& s, int width, int height) {
  const CameraDesc& c = s.camera;
  ordered_json materials = ordered_json::array();
  for (const MaterialDesc& m : s.materials) {
    materials.push_back({{"name", m.name},
                         {"kind", kind_name(m.kind)},
                         {"color", vec(m.color)},
                         {"roughness", number(m.roughness)}});
  }
  ordered_json time_steps = ordered_json::array();
  for (const PoseDesc& pose : s.poses) {
    ordered_json spheres = ordered_json::array(), capsules = ordered_json::array();
    for (const SphereDesc& p : pose.spheres) {
      spheres.push_back({{"center", vec(p.center)},
                         {"radius", number(p.radius)},
                         {"material", p.material},
                         {"part", p.part}});
    }
    for (const CapsuleDesc& p : pose.capsules) {
      capsules.push_back({{"a", vec(p.a)},
                          {"b", vec(p.b)},
                          {"radius", number(p.radius)},
                          {"material", p.material},
                          {"part", p.part}});
    }
    time_steps.push_back({{"spheres", std::move(spheres)}, {"capsules", std::move(capsules)}});
  }
  const GroundDesc& g = s.ground;
  ordered_json footprints = ordered_json::array();
  for (const Footprint& f : g.footprints) {
    footprints.push_back({{"x", number(f.x)}, {"z", number(f.z)}, {"radius", number(f.radius)}});
  }
  ordered_json sun = nullptr;
  if (s.sun) {
    sun = {{"direction", vec(s.sun->direction)},
           {"angular_radius", number(s.sun->angular_radius)},
           {"irradiance", vec(s.sun->irradiance)}};
  }
  ordered_json rect_lights = ordered_json::array();
  for (const RectLight& r : s.rect_lights) {
    rect_lights.push_back({{"corner", vec(r.corner)},
                           {"edge_u", vec(r.edge_u)},
                           {"edge_v", vec(r.edge_v)},
                           {"radiance", vec(r.radiance)}});
  }
  ordered_json camera = {{"eye", vec(c.eye)},
                         {"target", vec(c.target)},
                         {"up", vec(c.up)},
                         {"vfov_degrees", number(c.vfov_degrees)},
                         {"aperture_radius", number(c.aperture_radius)},
                         {"focus_distance", number(c.focus_distance)}};
  // Only an orthographic camera has the key, so a perspective scene's file is as it was.
  if (c.ortho_height > 0.0f) camera["ortho_height"] = number(c.ortho_height);
  if (!c.travel.empty()) {
    ordered_json travel = ordered_json::array();
    for (const Vec3f& t : c.travel) travel.push_back(vec(t));
    camera["travel"] = std::move(travel);
  }
  const ordered_json scene = {{"schema", kSchema},
                              {"image", {{"width", width}, {"height", height}}},
                              {"camera", std::move(camera)},
                              {"materials", std::move(materials)},
                              {"time_steps", std::move(time_steps)},
                              {"ground",
                               {{"enabled", g.enabled},
                                {"height", number(g.height)},
                                {"checker_size", number(g.checker_size)},
                                {"material_a", g.material_a},
                                {"material_b", g.material_b},
                                {"footprint_tint", vec(g.footprint_tint)},
                                {"footprints", std::move(footprints)}}},
                              {"sky",
                               {{"kind", sky_name(s.sky.kind)},
                                {"uniform", vec(s.sky.uniform)},
                                {"zenith", vec(s.sky.zenith)},
                                {"horizon", vec(s.sky.horizon)},
                                {"below", vec(s.sky.below)},
                                {"turbidity", number(s.sky.turbidity)},
                                {"sun_direction", vec(s.sky.sun_direction)},
                                {"scale", number(s.sky.scale)}}},
                              {"sun", std::move(sun)},
                              {"rect_lights", std::move(rect_lights)}};
  return dump_json(scene, scene_layout()) + "\n";
}

namespace {

// ---------------------------------------------------------------------------------------
// Reading: nlohmann/json parses (through its SAX interface, so that each value's place in
// the file is known), then every value is checked against the schema before the scene is
// built. Every problem is one line: FILE:LINE:COLUMN: KEY.PATH what; allowed RANGE.

using nlohmann::json;

constexpr size_t kMaxDepth = 32;  // the schema nests 5 deep
constexpr int kMaxMaterials = 4096;
constexpr int kMaxTimeSteps = 129;  // Embree's limit on an instance's time steps
constexpr int kMaxPrimitives = 1000000;
// Every ground hit tests every footprint: 100000 of them made a 32x18 still take minutes.
constexpr int kMaxFootprints = 4096;
constexpr int kMaxRectLights = 64;  // every light is sampled at every bounce

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string indexed(const std::string& path, size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

// A string as JSON writes it: quoted, escaped (a message stays one line).
std::string quoted(const std::string& s) {
  return json(s).dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The file and its text: turns a byte offset into LINE:COLUMN for messages.
class Where {
 public:
  Where(std::string_view text, std::string name) : text_(text), name_(std::move(name)) {}

  [[noreturn]] void fail(size_t offset, const std::string& path, const std::string& what) const {
    offset = std::min(offset, text_.size());
    size_t line = 1, line_start = 0;
    for (size_t i = 0; i < offset; ++i) {
      if (text_[i] == '\n') ++line, line_start = i + 1;
    }
    std::string message = name_ + ":" + std::to_string(line) + ":" +
                          std::to_string(offset - line_start + 1) + ": " +
                          (path.empty() ? what : path + " " + what);
    // One line, whatever a key or the file name holds.
    std::string clean;
    for (const char ch : message) {
      if (static_cast<unsigned char>(ch) < 0x20) {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned char>(ch));
        clean += escaped;
      } else {
        clean += ch;
      }
    }
    throw InputError(clean);
  }
  std::string_view text() const { return text_; }

 private:
  std::string_view text_;
  std::string name_;
};

// Where each value and each key begins (byte offsets), by key path such as
// "materials[2].roughness": nlohmann's values keep no positions of their own.
struct Positions {
  std::unordered_map<std::string, size_t> value, key;
};

// An input iterator over the text that publishes how far the parser has read, so the SAX
// handler knows where the token it is told about ends.
class TrackingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  TrackingIterator(const char* p, const char** read) : p_(p), read_(read) {}
  reference operator*() const { return *p_; }
  TrackingIterator& operator++() {
    *read_ = ++p_;
    return *this;
  }
  TrackingIterator operator++(int) {
    TrackingIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const TrackingIterator& other) const { return p_ == other.p_; }
  bool operator!=(const TrackingIterator& other) const { return p_ != other.p_; }

 private:
  const char* p_;
  const char** read_;
};

// nlohmann's SAX events build the document and record each value's and key's offset.
// The lexer has read exactly the token when it reports it (a number: one character more,
// to see it end), so a token's start is found by stepping back over it.
class Builder {
 public:
  Builder(const Where& where, const char** read) : where_(where), read_(read) {}

  json root;
  Positions positions;

  bool null() { return leaf(json(nullptr), read_offset() - 4); }
  bool boolean(bool b) { return leaf(json(b), read_offset() - (b ? 4 : 5)); }
  bool number_integer(json::number_integer_t v) { return leaf(json(v), number_start()); }
  bool number_unsigned(json::number_unsigned_t v) { return leaf(json(v), number_start()); }
  bool number_float(json::number_float_t v, const std::string&) {
    return leaf(json(v), number_start());
  }
  bool string(std::string& s) {
    const size_t at = string_start();
    return leaf(json(std::move(s)), at);
  }
  bool binary(json::binary_t&) { return leaf(json(), read_offset()); }  // not in JSON text
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(std::string& k) {
    Level& top = stack_.back();
    const size_t at = string_start();
    const std::string path = join(top.path, k);
    if (top.node->contains(k)) where_.fail(at, path, "is given twice; allowed once per object");
    positions.key[path] = at;
    top.key = std::move(k);
    top.has_key = true;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const json::exception& e) {
    // `position` counts the bytes read, the offending one last.
    const size_t at = position > 0 ? position - 1 : 0;
    const std::string path = error_path();
    if (e.id == 406) {  // a number beyond a double, such as 1e999
      where_.fail(number_start(), path,
                  "is not a finite number (it overflows a double); allowed finite numbers");
    }
    // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 14: why".
    std::string why = e.what();
    if (const size_t tag = why.find("] ");
        why.rfind("[json.exception", 0) == 0 && tag != std::string::npos) {
      why = why.substr(tag + 2);
    }
    if (why.rfind("parse error", 0) == 0) {
      if (const size_t colon = why.find(": "); colon != std::string::npos)
        why = why.substr(colon + 2);
    }
    if (why.size() > 240) why = why.substr(0, 240) + "...";
    where_.fail(at, path, (path.empty() ? "not valid JSON: " : "is not valid JSON: ") + why);
  }

 private:
  struct Level {
    json* node;
    std::string path;
    size_t index = 0;  // arrays: the next element's
    std::string key;   // objects: the key whose value comes next
    bool has_key = false;
  };

  size_t read_offset() const { return static_cast<size_t>(*read_ - where_.text().data()); }

  size_t string_start() const {
    // The closing quote was the last byte read; the opening one is the first quote before
    // it that no backslash escapes.
    const std::string_view t = where_.text();
    for (size_t i = read_offset() - 1; i-- > 0;) {
      if (t[i] != '"') continue;
      size_t slashes = 0;
      while (slashes < i && t[i - 1 - slashes] == '\\') ++slashes;
      if (slashes % 2 == 0) return i;
    }
    return 0;
  }

  size_t number_start() const {
    const std::string_view t = where_.text();
    auto in_number = [](char c) {
      return (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-';
    };
    size_t i = read_offset();
    if (i > 0 && !in_number(t[i - 1])) --i;  // the byte after the number
    while (i > 0 && in_number(t[i - 1])) --i;
    return i;
  }

  std::string error_path() const {
    if (stack_.empty()) return "";
    const Level& top = stack_.back();
    if (top.node->is_array()) return indexed(top.path, top.index);
    return top.has_key ? join(top.path, top.key) : top.path;
  }

  std::pair<json*, std::string> place(json v, size_t at) {
    if (stack_.empty()) {
      positions.value[""] = at;
      root = std::move(v);
      return {&root, ""};
    }
    Level& top = stack_.back();
    std::string path;
    json* slot = nullptr;
    if (top.node->is_array()) {
      path = indexed(top.path, top.index++);
      top.node->push_back(std::move(v));
      slot = &top.node->back();
    } else {
      path = join(top.path, top.key);
      top.has_key = false;
      slot = &(*top.node)[top.key];
      *slot = std::move(v);
    }
    positions.value[path] = at;
    return {slot, path};
  }

  bool leaf(json v, size_t at) {
    place(std::move(v), at);
    return true;
  }

  bool open(json container) {
    const size_t at = read_offset() - 1;  // the bracket
    if (stack_.size() >= kMaxDepth) {
      where_.fail(at, error_path(),
                  "nests too deeply; allowed " + std::to_string(kMaxDepth) + " levels");
    }
    auto [node, path] = place(std::move(container), at);
    stack_.push_back({node, std::move(path), 0, "", false});
    return true;
  }

  bool close() {
    stack_.pop_back();
    return true;
  }

  const Where& where_;
  const char** read_;
  std::vector<Level> stack_;  // the open objects and arrays, innermost last
};

struct Range {
  double lo, hi;
  bool open_lo = false;  // (lo, hi] rather than [lo, hi]
  bool contains(double x) const { return (open_lo ? x > lo : x >= lo) && x <= hi; }
  std::string text() const {
    return (open_lo ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + "]";
  }
};

const Range kCoordinate{-1e5, 1e5};   // m
const Range kRadius{0.0, 1e3, true};  // m
const Range kAlbedo{0.0, 1.0};        // a surface reflects at most what arrives
const Range kEmission{0.0, 1e6};      // radiance, irradiance
const Range kDirection{-1.0, 1.0};

// The camera's basis (check_camera_basis): the view at least 0.1 mm long, up at least
// 1 mm long and at least 0.06° (sine 1e-3) off the view, so every float of the basis is
// finite. The messages spell these numbers out.
constexpr float kMinViewLength = 1e-4f;
constexpr float kMinUpLength = 1e-3f;
constexpr float kMinUpSine = 1e-3f;

std::string a_type(const json& v) {
  switch (v.type()) {
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array of " + std::to_string(v.size());
    case json::value_t::string:
      return "a string";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::null:
      return "null";
    default:
      return "a number";
  }
}

using Keys = std::vector<std::string>;

// Checks every value of the parsed document against the schema and builds the scene.
class Reader {
 public:
  Reader(const Where& where, const Positions& positions) : where_(where), positions_(positions) {}

  SceneFile scene(const json& root) const {
    if (!root.is_object()) {
      fail("",
           "the file must hold one JSON object (a walk-render-scene/1 scene), not " + a_type(root));
    }
    object(root, "", "a scene", {"schema", "camera", "materials", "time_steps", "sky"},
           {"image", "ground", "sun", "rect_lights"});
    const std::string schema = text(root["schema"], "schema");
    if (schema != kSchema) fail("schema", "is " + quoted(schema) + "; allowed " + quoted(kSchema));

    SceneFile file;
    if (const json* image = find(root, "image")) {
      object(*image, "image", "the image", {"width", "height"}, {});
      file.width = integer(image->at("width"), "image.width", 1, kMaxImageSide);
      file.height = integer(image->at("height"), "image.height", 1, kMaxImageSide);
    }
    SceneDesc& s = file.scene;
    s.camera = camera(root["camera"], "camera");
    s.materials = materials(root["materials"], "materials");
    const int n = static_cast<int>(s.materials.size());
    s.poses = time_steps(root["time_steps"], "time_steps", n);
    if (const json* travel = find(root["camera"], "travel")) {
      // One translation per time step, like the poses.
      const int steps = static_cast<int>(s.poses.size());
      array(*travel, "camera.travel", steps, steps, "[x, y, z] translations, one per time step");
      for (size_t i = 0; i < travel->size(); ++i) {
        s.camera.travel.push_back(vec3((*travel)[i], indexed("camera.travel", i), kCoordinate));
      }
    }
    s.ground.enabled = false;  // no "ground": no ground
    if (const json* g = find(root, "ground")) s.ground = ground(*g, "ground", n);
    s.sky = sky(root["sky"], "sky");
    if (const json* sun = find(root, "sun"); sun && !sun->is_null()) s.sun = sun_light(*sun, "sun");
    if (const json* rects = find(root, "rect_lights")) {
      array(*rects, "rect_lights", 0, kMaxRectLights, "rectangular lights");
      for (size_t i = 0; i < rects->size(); ++i) {
        s.rect_lights.push_back(rect_light((*rects)[i], indexed("rect_lights", i)));
      }
    }
    return file;
  }

 private:
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    const auto it = positions_.value.find(path);
    where_.fail(it == positions_.value.end() ? 0 : it->second, path, what);
  }

  static const json* find(const json& node, const char* key) {
    const auto it = node.find(key);
    return it == node.end() ? nullptr : &*it;
  }

  // `node` must be an object holding every `required` key and no key outside `required`
  // and `optional`.
  void object(const json& node, const std::string& path, const std::string& what,
              const Keys& required, const Keys& optional) const {
    if (!node.is_object()) fail(path, "must be " + what + " (an object), not " + a_type(node));
    Keys known = required;
    known.insert(known.end(), optional.begin(), optional.end());
    for (const auto& item : node.items()) {
      const std::string& k = item.key();
      if (std::find(known.begin(), known.end(), k) != known.end()) continue;
      std::string message = "is not a key of " + what;
      if (const std::string near = nearest_name(k, known); !near.empty()) {
        message += " (did you mean " + near + "?)";
      }
      const std::string key_path = join(path, k);
      where_.fail(positions_.key.at(key_path), key_path, message + "; allowed: " + listed(known));
    }
    for (const std::string& k : required) {
      if (!node.contains(k)) {
        fail_missing(path, k, "is missing; " + what + " requires " + listed(required));
      }
    }
  }

  [[noreturn]] void fail_missing(const std::string& path, const std::string& key,
                                 const std::string& what) const {
    // Pointed at the object that lacks it.
    where_.fail(positions_.value.at(path), join(path, key), what);
  }

  void array(const json& node, const std::string& path, int lo, int hi,
             const std::string& what) const {
    if (!node.is_array()) fail(path, "must be an array of " + what + ", not " + a_type(node));
    const auto size = static_cast<double>(node.size());
    if (size < lo || size > hi) {
      fail(path, "has " + std::to_string(node.size()) + " entries; allowed [" + std::to_string(lo) +
                     ", " + std::to_string(hi) + "]");
    }
  }

  double number(const json& v, const std::string& path, const Range& r) const {
    if (!v.is_number()) fail(path, "must be a number in " + r.text() + ", not " + a_type(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(path, "is not a finite number; allowed " + r.text());
    if (!r.contains(x))
      fail(path, "is " + format_number(x) + ", out of range; allowed " + r.text());
    return x;
  }

  // The scene holds floats: a number whose float is zero or subnormal (1e-40) would pass
  // a range such as (0, 1000] as a double and reach Embree as 0.
  float real(const json& v, const std::string& path, const Range& r) const {
    const double x = number(v, path, r);
    const auto f = static_cast<float>(x);
    if (x != 0.0 && !std::isnormal(f)) {
      fail(path, "is " + format_number(x) + ", too small for a float (below " +
                     format_number(std::numeric_limits<float>::min()) + "); allowed 0 or " +
                     r.text() + " beyond that");
    }
    return f;
  }

  int integer(const json& v, const std::string& path, int lo, int hi,
              const std::string& note = "") const {
    const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]" + note;
    if (!v.is_number()) fail(path, "must be an integer in " + range + ", not " + a_type(v));
    const double x = v.get<double>();
    if (!std::isfinite(x) || x != std::floor(x)) {
      fail(path, "is " + format_number(x) + ", not an integer; allowed integers in " + range);
    }
    if (x < lo || x > hi) fail(path, "is " + format_number(x) + ", out of range; allowed " + range);
    return static_cast<int>(x);
  }

  int material_index(const json& v, const std::string& path, int materials) const {
    return integer(v, path, 0, materials - 1,
                   " (an index into materials, which has " + std::to_string(materials) +
                       (materials == 1 ? " entry)" : " entries)"));
  }

  Vec3f vec3(const json& v, const std::string& path, const Range& r,
             const char* form = "[x, y, z]") const {
    if (!v.is_array() || v.size() != 3) {
      fail(path,
           std::string("must be ") + form + ", 3 numbers in " + r.text() + ", not " + a_type(v));
    }
    Vec3f out;
    for (int i = 0; i < 3; ++i) out[i] = real(v[static_cast<size_t>(i)], indexed(path, i), r);
    return out;
  }

  Color color(const json& v, const std::string& path, const Range& r) const {
    return vec3(v, path, r, "[r, g, b]");
  }

  Vec3f unit(const json& v, const std::string& path) const {
    const Vec3f d = vec3(v, path, kDirection);
    const double length = std::sqrt(double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z);
    if (std::abs(length - 1.0) > 1e-3) {
      fail(path,
           "has length " + format_number(length) + "; allowed a unit vector (length 1 ± 0.001)");
    }
    return d;
  }

  std::string text(const json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "must be a string, not " + a_type(v));
    return v.get<std::string>();
  }

  bool boolean(const json& v, const std::string& path) const {
    if (!v.is_boolean()) fail(path, "must be true or false, not " + a_type(v));
    return v.get<bool>();
  }

  // One of `names`; the index of the one given.
  size_t choice(const json& v, const std::string& path, const Keys& names) const {
    const std::string s = text(v, path);
    for (size_t i = 0; i < names.size(); ++i) {
      if (s == names[i]) return i;
    }
    std::string message = "is " + quoted(s) + "; allowed: " + listed(names);
    if (const std::string near = nearest_name(s, names); !near.empty()) {
      message += " (did you mean " + near + "?)";
    }
    fail(path, message);
  }

  CameraDesc camera(const json& v, const std::string& path) const {
    object(v, path, "the camera", {"eye", "target"},
           {"up", "vfov_degrees", "aperture_radius", "focus_distance", "ortho_height", "travel"});
    CameraDesc c;
    c.eye = vec3(v["eye"], join(path, "eye"), kCoordinate);
    c.target = vec3(v["target"], join(path, "target"), kCoordinate);
    if (const json* up = find(v, "up")) c.up = vec3(*up, join(path, "up"), kCoordinate);
    if (const json* f = find(v, "vfov_degrees")) {
      c.vfov_degrees = real(*f, join(path, "vfov_degrees"), {1.0, 179.0});
    }
    if (const json* a = find(v, "aperture_radius")) {
      c.aperture_radius = real(*a, join(path, "aperture_radius"), {0.0, 10.0});
    }
    if (const json* f = find(v, "focus_distance")) {
      c.focus_distance = real(*f, join(path, "focus_distance"), {0.0, 1e5});
    }
    if (const json* o = find(v, "ortho_height")) {
      c.ortho_height = real(*o, join(path, "ortho_height"), {0.0, 1e5});
    }
    check_camera_basis(c, path);
    return c;
  }

  // The camera builds its basis in float (raytrace/camera.cpp): forward = normalize(target −
  // eye), right = normalize(cross(forward, up)). That basis is checked in float too: an up
  // of [1e-30, 0, 0] is not zero in double, but its float cross product underflows, the
  // rays become NaN and Embree aborts the process.
  void check_camera_basis(const CameraDesc& c, const std::string& path) const {
    const Vec3f view = c.target - c.eye;
    if (!(glm::length(view) >= kMinViewLength)) {
      fail(join(path, "target"),
           "is at the eye; allowed a point at least 0.0001 m from camera.eye");
    }
    const Vec3f forward = glm::normalize(view);
    const float up_length = glm::length(c.up);
    const float sine = glm::length(glm::cross(forward, c.up)) / up_length;
    const Vec3f right = glm::normalize(glm::cross(forward, c.up));  // as the camera does
    const bool finite = std::isfinite(right.x) && std::isfinite(right.y) && std::isfinite(right.z);
    if (!(up_length >= kMinUpLength) || !(sine >= kMinUpSine) || !finite) {
      auto text = [](float x) { return format_number(rounded_to_digits(x, 7)); };
      const std::string value =
          "= [" + text(c.up.x) + ", " + text(c.up.y) + ", " + text(c.up.z) + "]: ";
      const std::string why = !(up_length >= kMinUpLength)
                                  ? "is zero or too short (length " + format_number(up_length) + ")"
                                  : "is along the view (target − eye)";
      fail(join(path, "up"), value + why +
                                 "; allowed a direction at least 0.001 long and not along the "
                                 "view (at least 0.06° off it)");
    }
  }

  std::vector<MaterialDesc> materials(const json& v, const std::string& path) const {
    array(v, path, 1, kMaxMaterials, "materials");
    std::vector<MaterialDesc> out;
    for (size_t i = 0; i < v.size(); ++i) {
      const std::string at = indexed(path, i);
      const json& m = v[i];
      object(m, at, "a material", {"kind", "color"}, {"name", "roughness"});
      MaterialDesc d;
      if (const json* name = find(m, "name")) d.name = text(*name, join(at, "name"));
      d.kind =
          static_cast<BsdfKind>(choice(m["kind"], join(at, "kind"),
                                       {kind_name(BsdfKind::Diffuse), kind_name(BsdfKind::Plastic),
                                        kind_name(BsdfKind::Metal)}));
      d.color = color(m["color"], join(at, "color"), kAlbedo);
      if (const json* r = find(m, "roughness"))
        d.roughness = real(*r, join(at, "roughness"), {0, 1});
      out.push_back(d);
    }
    return out;
  }

  std::vector<PoseDesc> time_steps(const json& v, const std::string& path, int materials) const {
    array(v, path, 1, kMaxTimeSteps, "time steps");
    std::vector<PoseDesc> poses;
    for (size_t k = 0; k < v.size(); ++k) {
      const std::string at = indexed(path, k);
      const json& step = v[k];
      object(step, at, "a time step", {}, {"spheres", "capsules"});
      PoseDesc pose;
      if (const json* spheres = find(step, "spheres")) {
        const std::string list = join(at, "spheres");
        array(*spheres, list, 0, kMaxPrimitives, "spheres");
        for (size_t i = 0; i < spheres->size(); ++i) {
          const std::string p = indexed(list, i);
          const json& s = (*spheres)[i];
          object(s, p, "a sphere", {"center", "radius", "material"}, {"part"});
          SphereDesc d{};
          d.center = vec3(s["center"], join(p, "center"), kCoordinate);
          d.radius = real(s["radius"], join(p, "radius"), kRadius);
          d.material = material_index(s["material"], join(p, "material"), materials);
          if (const json* part = find(s, "part"))
            d.part = integer(*part, join(p, "part"), 0, 1 << 30);
          pose.spheres.push_back(d);
        }
      }
      if (const json* capsules = find(step, "capsules")) {
        const std::string list = join(at, "capsules");
        array(*capsules, list, 0, kMaxPrimitives, "capsules");
        for (size_t i = 0; i < capsules->size(); ++i) {
          const std::string p = indexed(list, i);
          const json& c = (*capsules)[i];
          object(c, p, "a capsule", {"a", "b", "radius", "material"}, {"part"});
          CapsuleDesc d{};
          d.a = vec3(c["a"], join(p, "a"), kCoordinate);
          d.b = vec3(c["b"], join(p, "b"), kCoordinate);
          d.radius = real(c["radius"], join(p, "radius"), kRadius);
          d.material = material_index(c["material"], join(p, "material"), materials);
          if (const json* part = find(c, "part"))
            d.part = integer(*part, join(p, "part"), 0, 1 << 30);
          pose.capsules.push_back(d);
        }
      }
      if (k == 0) {
        const size_t total = pose.spheres.size() + pose.capsules.size();
        if (total > size_t(kMaxPrimitives)) {
          fail(at, "has " + std::to_string(total) + " primitives (spheres and capsules); allowed " +
                       "at most " + std::to_string(kMaxPrimitives));
        }
      }
      if (k > 0) same_primitives(poses.front(), pose, at);
      poses.push_back(std::move(pose));
    }
    return poses;
  }

  // A time step only moves the primitives of the first one (motion blur instances them).
  void same_primitives(const PoseDesc& first, const PoseDesc& pose, const std::string& at) const {
    const std::string rule = " as time_steps[0] (a time step only moves its primitives)";
    auto count = [&](size_t n, size_t n0, const char* what) {
      if (n != n0) {
        const std::string list = join(at, what);
        fail(positions_.value.count(list) ? list : at,
             "has " + std::to_string(n) + " " + what + "; allowed " + std::to_string(n0) + rule);
      }
    };
    count(pose.spheres.size(), first.spheres.size(), "spheres");
    count(pose.capsules.size(), first.capsules.size(), "capsules");
    auto same = [&](const std::string& p, const char* key, double x, double x0) {
      if (x != x0) {
        fail(join(p, key),
             "is " + format_number(x) + "; allowed " + format_number(x0) + ", the same" + rule);
      }
    };
    for (size_t i = 0; i < pose.spheres.size(); ++i) {
      const std::string p = indexed(join(at, "spheres"), i);
      same(p, "radius", pose.spheres[i].radius, first.spheres[i].radius);
      same(p, "material", pose.spheres[i].material, first.spheres[i].material);
    }
    for (size_t i = 0; i < pose.capsules.size(); ++i) {
      const std::string p = indexed(join(at, "capsules"), i);
      same(p, "radius", pose.capsules[i].radius, first.capsules[i].radius);
      same(p, "material", pose.capsules[i].material, first.capsules[i].material);
    }
  }

  GroundDesc ground(const json& v, const std::string& path, int materials) const {
    object(v, path, "the ground", {"material_a"},
           {"enabled", "height", "checker_size", "material_b", "footprint_tint", "footprints"});
    GroundDesc g;
    if (const json* e = find(v, "enabled")) g.enabled = boolean(*e, join(path, "enabled"));
    if (const json* h = find(v, "height")) g.height = real(*h, join(path, "height"), kCoordinate);
    if (const json* c = find(v, "checker_size")) {
      g.checker_size = real(*c, join(path, "checker_size"), {0.0, 100.0});
    }
    g.material_a = material_index(v["material_a"], join(path, "material_a"), materials);
    g.material_b = g.material_a;
    if (const json* b = find(v, "material_b")) {
      g.material_b = material_index(*b, join(path, "material_b"), materials);
    }
    if (const json* t = find(v, "footprint_tint")) {
      g.footprint_tint = color(*t, join(path, "footprint_tint"), kAlbedo);
    }
    if (const json* prints = find(v, "footprints")) {
      const std::string list = join(path, "footprints");
      array(*prints, list, 0, kMaxFootprints, "footprints");
      for (size_t i = 0; i < prints->size(); ++i) {
        const std::string p = indexed(list, i);
        const json& f = (*prints)[i];
        object(f, p, "a footprint", {"x", "z", "radius"}, {});
        g.footprints.push_back({real(f["x"], join(p, "x"), kCoordinate),
                                real(f["z"], join(p, "z"), kCoordinate),
                                real(f["radius"], join(p, "radius"), kRadius)});
      }
    }
    return g;
  }

  SkySettings sky(const json& v, const std::string& path) const {
    object(v, path, "the sky", {"kind"},
           {"uniform", "zenith", "horizon", "below", "turbidity", "sun_direction", "scale"});
    SkySettings s;
    s.kind = static_cast<SkyKind>(choice(
        v["kind"], join(path, "kind"),
        {sky_name(SkyKind::Uniform), sky_name(SkyKind::Gradient), sky_name(SkyKind::Daylight)}));
    auto colour = [&](const char* key, Color& out) {
      if (const json* c = find(v, key)) out = color(*c, join(path, key), kEmission);
    };
    colour("uniform", s.uniform);
    colour("zenith", s.zenith);
    colour("horizon", s.horizon);
    colour("below", s.below);
    if (const json* t = find(v, "turbidity"))
      s.turbidity = real(*t, join(path, "turbidity"), {2, 10});
    if (const json* d = find(v, "sun_direction"))
      s.sun_direction = unit(*d, join(path, "sun_direction"));
    if (const json* k = find(v, "scale")) s.scale = real(*k, join(path, "scale"), kEmission);
    return s;
  }

  SunLight sun_light(const json& v, const std::string& path) const {
    object(v, path, "the sun (or null)", {"direction"}, {"angular_radius", "irradiance"});
    SunLight sun;
    sun.direction = unit(v["direction"], join(path, "direction"));
    if (const json* r = find(v, "angular_radius")) {
      sun.angular_radius = real(*r, join(path, "angular_radius"), {0.0001, 0.5});
    }
    if (const json* e = find(v, "irradiance"))
      sun.irradiance = color(*e, join(path, "irradiance"), kEmission);
    return sun;
  }

  RectLight rect_light(const json& v, const std::string& path) const {
    object(v, path, "a rectangular light", {"corner", "edge_u", "edge_v"}, {"radiance"});
    RectLight r;
    r.corner = vec3(v["corner"], join(path, "corner"), kCoordinate);
    r.edge_u = vec3(v["edge_u"], join(path, "edge_u"), kCoordinate);
    r.edge_v = vec3(v["edge_v"], join(path, "edge_v"), kCoordinate);
    if (const json* e = find(v, "radiance"))
      r.radiance = color(*e, join(path, "radiance"), kEmission);
    // Its normal is normalize(cross(edge_u, edge_v)): the edges must span some area.
    if (glm::length(glm::cross(glm::dvec3(r.edge_u), glm::dvec3(r.edge_v))) < 1e-8) {
      fail(join(path, "edge_v"),
           "is along edge_u (or zero), so the light has no area; allowed "
           "edges spanning at least 1e-08 m²");
    }
    return r;
  }

  const Where& where_;
  const Positions& positions_;
};

}  // namespace

SceneFile scene_from_json(std::string_view text, const std::string& name) {
  const Where where(text, name);
  const char* read = text.data();
  Builder builder(where, &read);
  json::sax_parse(TrackingIterator(text.data(), &read),
                  TrackingIterator(text.data() + text.size(), &read), &builder);
  return Reader(where, builder.positions).scene(builder.root);
}

SceneFile read_scene_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError("--scene " + path + ": cannot read it (" +
                     (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file") +
                     ")");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError("--scene " + path + ": cannot read it");
  return scene_from_json(text.str(), path);
}

}  // namespace walk::rt
