#include "preview/gl/bench.h"

#include <GL/freeglut.h>

#include <chrono>

#include "preview/gl/frame_draw.h"
#include "preview/gl/gl_context.h"
#include "preview/gl/offscreen.h"
#include "preview/hud_text.h"

namespace preview {

std::string run_bench(ViewState& state, const PreviewOptions& options, const FrameDrawer& drawer) {
  const Size size = options.size;
  WindowFrame picture;
  glutDisplayFunc([] {});  // GLUT insists on one; the bench draws in its own loop
  for (int i = 0; i < 10; ++i) glutMainLoopEvent();  // let the window map first
  auto draw_one = [&] {
    state.player.step_frames(state.timeline(), 1);  // a new pose every frame, as in playback
    picture.begin(size.width, size.height, options.window_samples);
    drawer.draw(state, size.width, size.height);
    picture.end();
    glutSwapBuffers();
    glFinish();
  };
  draw_one();  // warm-up: the first frame compiles shaders in the driver
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < options.bench_frames; ++i) draw_one();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // A frame that draws nothing fast would be no measure: say if OpenGL complained.
  const GLenum error = glGetError();
  const std::string gl_errors =
      error == GL_NO_ERROR ? "no OpenGL errors" : printf_string("OpenGL error 0x%04x", error);
  return printf_string(
      "walk-preview bench: %.1f fps (%d frames in %.2f s, %dx%d, %s, %d samples, %s, %s, %s)",
      options.bench_frames / seconds, options.bench_frames, seconds, size.width, size.height,
      std::string(walk::figure_name(state.session.spec().figure)).c_str(), picture.samples(),
      drawer.text().kind(), gl_renderer_name().c_str(), gl_errors.c_str());
}

}  // namespace preview
