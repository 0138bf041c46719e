#include "preview/gl/window.h"

#include <GL/freeglut.h>

#include <chrono>
#include <memory>

#include "preview/gl/frame_draw.h"
#include "preview/gl/glut_keys.h"
#include "preview/gl/offscreen.h"
#include "preview/gl/snapshot.h"
#include "preview/render_launcher.h"

namespace preview {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNoticeSeconds = 6.0;
constexpr unsigned kTickMs = 15;

struct Window {
  ViewState& state;
  PreviewOptions options;
  FrameDrawer drawer;
  WindowFrame picture;
  RenderLauncher launcher;
  int width, height;
  Clock::time_point last_tick = Clock::now();
  std::string shown_notice = {};
  Clock::time_point notice_since = Clock::now();
  int drag_x = -1, drag_y = -1;
};

Window* g_window = nullptr;

void act(Window& w, std::string_view key) {
  press(w.state, key);
  serve_requests(w.state, w.drawer, w.launcher, {w.width, w.height}, w.options.picture_samples);
  if (w.state.requests.quit) glutLeaveMainLoop();
}

void on_key_name(const std::string& name) {
  if (name.empty()) return;
  act(*g_window, name);
  glutPostRedisplay();
}

void on_display() {
  Window& w = *g_window;
  w.picture.begin(w.width, w.height, w.options.window_samples);
  w.drawer.draw(w.state, w.width, w.height);
  w.picture.end();
  glutSwapBuffers();
}

void on_reshape(int width, int height) {
  g_window->width = std::max(width, 1);
  g_window->height = std::max(height, 1);
  glutPostRedisplay();
}

void on_keyboard(unsigned char key, int, int) {
  on_key_name(key_name_of_char(key));
}
void on_special(int key, int, int) {
  on_key_name(key_name_of_special(key));
}

void on_mouse(int button, int button_state, int x, int y) {
  Window& w = *g_window;
  const Layout layout = w.drawer.layout(w.state, w.width, w.height);
  if (button_state == GLUT_DOWN && (button == 3 || button == 4)) {  // the wheel
    const int direction = button == 3 ? +1 : -1;
    if (layout.lesson.rect.contains(x, y)) {
      scroll_lesson(w.state, -direction);
      w.drawer.clamp_scroll(w.state, w.width, w.height);
    } else if (const auto click = param_click(layout, x, y)) {
      step_param(w.state, click->index, direction);
    } else if (!layout.params.rect.contains(x, y)) {
      zoom(w.state, direction);
    }
    glutPostRedisplay();
  } else if (button == GLUT_LEFT_BUTTON) {
    // A click in the parameter panel selects a row, steps it ([−] [+]) or types its value.
    const auto click = param_click(layout, x, y);
    if (button_state == GLUT_DOWN && click) {
      if (click->direction != 0) {
        step_param(w.state, click->index, click->direction);
      } else {
        w.state.params.select(click->index);
        start_typing(w.state);
      }
      glutPostRedisplay();
      return;
    }
    const bool in_panel = layout.params.rect.contains(x, y) || layout.lesson.rect.contains(x, y);
    w.drag_x = button_state == GLUT_DOWN && !in_panel ? x : -1;
    w.drag_y = y;
  }
}

void on_motion(int x, int y) {
  Window& w = *g_window;
  if (w.drag_x < 0) return;
  // Dragging in a fixed view turns it into the orbit view from where it was.
  Camera& camera = w.state.camera;
  if (camera.mode != ViewMode::Orbit) {
    camera.yaw = camera.mode == ViewMode::Side ? 0.0 : walk::kPi / 2;
    camera.pitch = 0.0;
    camera.mode = ViewMode::Orbit;
  }
  camera.orbit(-0.008 * (x - w.drag_x), 0.008 * (y - w.drag_y));
  w.drag_x = x;
  w.drag_y = y;
  glutPostRedisplay();
}

void on_tick(int) {
  Window& w = *g_window;
  const Clock::time_point now = Clock::now();
  const double seconds = std::chrono::duration<double>(now - w.last_tick).count();
  w.last_tick = now;
  bool redraw = w.state.player.playing();
  w.state.player.tick(w.state.timeline(), seconds);
  if (const auto done = w.launcher.poll()) {
    w.state.notice = *done;
    w.state.render_status = *done;
    redraw = true;
  } else if (w.launcher.running()) {
    // The render's clock, once a second, until it ends (a render takes a minute or more).
    const std::string status = w.launcher.status();
    if (status != w.state.render_status) {
      w.state.render_status = status;
      if (w.state.notice.rfind("walk-render", 0) == 0 || w.state.notice.empty()) {
        w.state.notice = status;
      }
      redraw = true;
    }
  }
  if (w.state.notice != w.shown_notice) {
    w.shown_notice = w.state.notice;
    w.notice_since = now;
  } else if (!w.state.notice.empty() &&
             std::chrono::duration<double>(now - w.notice_since).count() > kNoticeSeconds) {
    w.state.notice.clear();
    redraw = true;
  }
  if (redraw) glutPostRedisplay();
  glutTimerFunc(kTickMs, on_tick, 0);
}

}  // namespace

void run_window(ViewState& state, const PreviewOptions& options,
                const std::vector<std::string>& replay) {
  Window window{state,
                options,
                FrameDrawer{},
                WindowFrame{},
                RenderLauncher{},
                options.size.width,
                options.size.height};
  g_window = &window;
  for (const std::string& key : replay) {
    if (state.requests.quit) break;  // the keys after q would act on a closed program
    act(window, key);
  }
  if (state.requests.quit) return;  // glutMainLoop would forget a quit asked before it ran
  glutDisplayFunc(on_display);
  glutReshapeFunc(on_reshape);
  glutKeyboardFunc(on_keyboard);
  glutSpecialFunc(on_special);
  glutMouseFunc(on_mouse);
  glutMotionFunc(on_motion);
  glutTimerFunc(kTickMs, on_tick, 0);
  glutMainLoop();
  g_window = nullptr;
}

}  // namespace preview
