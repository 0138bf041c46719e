// --dump-scene and --scene: a frame's exact primitives, materials, lights and camera as
// JSON, so the same scene can be rebuilt in another renderer or rendered again from the
// file. docs/render.md documents the schema ("walk-render-scene/1") and the reader's checks.
#pragma once

#include <string>
#include <string_view>

#include "raytrace/scene_desc.h"

namespace walk::rt {

// Every number is written with 9 significant digits, enough to read each float back
// bit for bit: scene_to_json(scene_from_json(text)) == text for any text it wrote.
std::string scene_to_json(const SceneDesc& scene, int width, int height);

// A scene read back, with the image size it was written for.
struct SceneFile {
  SceneDesc scene;
  int width = 1280, height = 720;
};

// Parses walk-render-scene/1 text. Every value is checked (type, range, material indices,
// unknown and missing keys, time steps that disagree) before anything is built, and the
// first problem is thrown as an InputError of one line:
//   NAME:LINE:COLUMN: KEY.PATH what is wrong; allowed RANGE
// `name` is the file named in messages.
SceneFile scene_from_json(std::string_view text, const std::string& name);

// Reads and parses `path` (InputError when it cannot be read).
SceneFile read_scene_file(const std::string& path);

}  // namespace walk::rt
