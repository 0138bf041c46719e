// --dump-scene: a frame's exact primitives, materials, lights and camera as JSON, so the
// same scene can be rebuilt in another renderer. docs/render.md documents the schema
// ("walk-render-scene/1").
#pragma once

#include <string>

#include "scene_desc.h"

namespace walk::rt {

std::string scene_to_json(const SceneDesc& scene, int width, int height);

}  // namespace walk::rt
