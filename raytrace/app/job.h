// What the four drivers share: the solved walk ready to render, an image job (a scene
// built when it is rendered, and the files it goes to), and the framing every driver uses
// (poses within the shutter, a camera that frames a box, the box that tracks the figure).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "raytrace/app/options.h"
#include "raytrace/app/plate.h"
#include "raytrace/app/scene_json.h"
#include "raytrace/app/walk_scene.h"

namespace walk::rt {

// The solved walk and every frame's shapes, shared by all the images of a run.
struct Walk {
  Timeline timeline;
  FigureKind figure;
  std::vector<Shapes> shapes;
  std::array<Vec3f, 2> box;  // around every frame
  float widest = 0.0f;       // the widest any one frame is along x
  int frame_count() const { return static_cast<int>(shapes.size()); }
};

// Solves the options' walk and makes every frame's shapes.
Walk solve_for_render(const RenderOptions& options);

// One panel of a plate (the strip, its contact sheet): a frame's scene and its caption.
struct Panel {
  std::function<SceneDesc()> scene;
  Caption caption;
};

struct ImageJob {
  int number;                        // the frame number in names and metadata
  std::function<SceneDesc()> scene;  // built only when rendered; a plate's: its first panel's
  std::vector<std::string> paths;    // one per format
  // A plate: these panels rendered one by one on plate_layout's grid, captioned (PNG);
  // empty: the image is `scene`.
  std::vector<Panel> panels;
  PlateLayout plate;  // where the panels go
};

// The run's framing: the options, the walk (empty for a scene file) and the image size.
struct JobContext {
  const RenderOptions& options;
  const Walk& walk;
  const std::optional<SceneFile>& file;  // still --scene
  int width, height;

  // The frame --frame or --at names (default: the middle of the first step).
  int chosen_frame() const;
  // A camera from `view` on the figure in `box` and its shadow (figure_and_shadow), at
  // their middle, as near as keeps them all in the frame.
  CameraDesc frame(const std::array<Vec3f, 2>& box, const ViewAngles& view) const;
  // A scene of these poses, the camera framing `box` and its shadow from `view`; a fixed distance
  // (turntables, sequences) keeps the zoom put while the view moves.
  SceneDesc scene_with(std::vector<PoseDesc> poses, const std::array<Vec3f, 2>& box,
                       const ViewAngles& view, float distance = 0.0f) const;
  // The poses within the shutter around `frame` (one when the shutter is closed).
  std::vector<PoseDesc> shutter_poses(int frame) const;
  // The whole walk's box, slid along x to follow this frame's figure.
  std::array<Vec3f, 2> tracking_box(int frame) const;
  // How the tracking camera moves over the shutter around `frame`, at the time steps of
  // shutter_poses (none when the shutter is closed): the box's slide, interpolated as the
  // poses are, so the figure stays sharp and the ground blurs past, as a tracking shot.
  std::vector<Vec3f> shutter_travel(int frame) const;
  // A numbered frame's files in `folder`, one per format.
  std::vector<std::string> outputs(const std::string& folder, int number) const;
  // -o (or `fallback`) for a one-image driver; into the folder when -o is one.
  std::string single_output(const std::string& fallback) const;
};

// "out/<driver>": where a many-image driver writes without -o.
std::string default_folder(Driver d);

}  // namespace walk::rt
