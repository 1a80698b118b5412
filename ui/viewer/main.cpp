// semdp-view: the interactive viewer (`semdp view ENV` runs this program). The main loop is
// short on purpose: input -> Update -> Render -> BuildGui, with the scripted events of
// --script fed through the same input calls as the mouse and keyboard.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>

#include "app/cli/cli.h"
#include "app/cli/plan_options.h"
#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/env/env_spec.h"
#include "engine/env/episode_end.h"
#include "engine/learn/checkpoint.h"
#include "engine/learn/learned_follower.h"
#include "ui/io/image_io.h"
#include "ui/panels/font_atlas.h"
#include "ui/render/gl_headers.h"
#include "ui/session/input_script.h"
#include "ui/viewer/viewer_app.h"

namespace {

semdp::ui::ViewerApp* g_app = nullptr;

bool ImGuiWantsMouse() {
  return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse;
}

void OnMouseButton(GLFWwindow* w, int button, int action, int mods) {
  if (ImGuiWantsMouse() && action == GLFW_PRESS) return;
  double x, y;
  glfwGetCursorPos(w, &x, &y);
  g_app->MouseButton(button == GLFW_MOUSE_BUTTON_LEFT, action == GLFW_PRESS, x, y,
                     (mods & GLFW_MOD_SHIFT) || button == GLFW_MOUSE_BUTTON_MIDDLE);
}
void OnCursor(GLFWwindow*, double x, double y) {
  g_app->MouseMove(x, y);
}
void OnScroll(GLFWwindow*, double, double dy) {
  if (!ImGuiWantsMouse()) g_app->Scroll(dy);
}
void OnKey(GLFWwindow*, int key, int, int action, int mods) {
  if (action != GLFW_PRESS || (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard))
    return;
  using semdp::ui::ViewerKey;
  std::optional<ViewerKey> k;
  switch (key) {
    case GLFW_KEY_SPACE:
      k = ViewerKey::kPause;
      break;
    case GLFW_KEY_RIGHT:
      k = ViewerKey::kStepEnv;
      break;
    case GLFW_KEY_N:
      k = ViewerKey::kStepHigh;
      break;
    case GLFW_KEY_R:
      k = ViewerKey::kReset;
      break;
    case GLFW_KEY_ENTER:
      k = ViewerKey::kCommit;
      break;
    case GLFW_KEY_ESCAPE:
      k = ViewerKey::kCancel;
      break;
    case GLFW_KEY_F1:
      k = ViewerKey::kHelp;
      break;
    case GLFW_KEY_T:
      k = ViewerKey::kTopCamera;
      break;
    case GLFW_KEY_F:
      k = ViewerKey::kFollowCamera;
      break;
    case GLFW_KEY_TAB:
      k = (mods & GLFW_MOD_SHIFT) ? ViewerKey::kToggleRight : ViewerKey::kToggleLeft;
      break;
    default:
      break;
  }
  if (k) g_app->Key(*k);
}

int Run(int argc, char** argv) {
  using namespace semdp;
  std::vector<cli::Option> options = {
      {"seed", "S", "reset seed", "0"},
      {"policy", "NAME|PATH",
       "who picks subgoals: mouse|scripted|random or a train checkpoint (a baseline's acts on "
       "raw actions; default: last used)",
       ""},
      {"size", "WxH", "window size, each side 16..8192 (default: last used, else 1280x720)", ""},
      {"script", "FILE", "replay timed input events (format in the README)", ""},
      {"frames", "N", "quit after N frames (1..1000000)", ""},
      {"screenshot", "OUT.png", "write the last frame as a PNG", ""},
      {"log", "FILE", "one JSON line per frame (subgoal, eps, lambda, clearance, plans)", ""},
      {"camera", "NAME", "follow|fixednear|fixedfar|top (default: last used)", ""},
      {"at-end", "RULE",
       "at an episode's end: next (the next seed at once), pause-early (pause on an early end, "
       "such as an Ant flip) or pause (default: last used, else pause-early)",
       ""},
      {"quality", "", "shadows, reflections and MSAA (slow without a GPU)", ""},
      {"fresh", "", "ignore and do not save the persisted settings", ""}};
  for (const cli::Option& o : app::LoopOptions()) options.push_back(o);  // --follower, --d-min
  cli::Command cmd(
      "view",
      "The interactive viewer and planning debugger: the SE-MDP loop live, every overlay,\n"
      "the planner's panels (or a baseline's actor on raw actions). Left-drag on the floor\n"
      "sets the subgoal; F1 lists the keys.",
      {"ENV"}, options);
  if (!cmd.Parse(std::vector<std::string>(argv + 1, argv + argc))) return 0;
  ui::ViewerConfig config;
  config.session.env = ParseEnvName(cmd.Positional(0)).Name();
  config.session.seed = static_cast<uint64_t>(cmd.GetInt64("seed", 0));
  config.log_path = cmd.Get("log");
  const bool fresh = cmd.Has("fresh");
  ui::PersistedSettings settings = fresh ? ui::PersistedSettings() : ui::PersistedSettings::Load();
  if (cmd.Has("policy")) settings.policy = cmd.Get("policy");
  std::optional<Json> header;  // a checkpoint's, read once here
  if (std::filesystem::is_regular_file(settings.policy)) {
    header = learn::ReadCheckpointHeader(settings.policy);
    app::NoteOtherPhysics(settings.policy, *header);
    const std::string method = learn::PolicyMethodOf(&*header);
    if (learn::IsBaselineMethod(method)) app::RefusePlannerOptions(cmd, "a " + method + " policy");
  }
  if (cmd.Has("camera")) settings.camera = cmd.Get("camera");
  if (cmd.Has("at-end")) settings.at_end = AtEpisodeEndName(ParseAtEpisodeEnd(cmd.Get("at-end")));
  config.quality = cmd.Has("quality");
  app::ParseLoopOptions(cmd, &config.session.loop);
  if (header) app::UseCheckpointFollower(settings.policy, *header, &config.session.loop);
  config.session.follower_pinned = cmd.Has("follower");
  // The Ant has no analytic follower: refuse it at once when none is shipped either.
  learn::ResolveFollowerPath(ParseEnvName(config.session.env).robot,
                             config.session.loop.follower_path, AssetPath("policies"));
  if (cmd.Has("size"))
    cli::ParseSize(cmd.Get("size"), "--size", &settings.window_w, &settings.window_h);
  std::vector<ui::InputEvent> script;
  if (cmd.Has("script"))
    script = ui::ParseInputScript(ReadUserFile(cmd.Get("script")), cmd.Get("script"));
  const int frames =
      cmd.Has("frames") ? cmd.GetInt("frames", 1, static_cast<int>(ui::kMaxScriptFrame)) : -1;
  const std::string shot = cmd.Get("screenshot");
  if (!shot.empty()) ui::CheckWritable(shot);

  InstallMujocoHandlers();
  if (!glfwInit()) ThrowRuntime("cannot open a window: no display (try semdp record, or xvfb-run)");
  if (config.quality) glfwWindowHint(GLFW_SAMPLES, 4);
  GLFWwindow* window = glfwCreateWindow(settings.window_w, settings.window_h,
                                        ("semdp " + config.session.env).c_str(), nullptr, nullptr);
  if (window == nullptr) {
    glfwTerminate();
    ThrowRuntime("cannot open a window with an OpenGL context");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(script.empty() && frames < 0 ? 1 : 0);  // scripted runs go flat out
  int fw, fh;
  glfwGetFramebufferSize(window, &fw, &fh);
  {
    ui::ViewerApp app(config, settings, fw, fh);
    g_app = &app;
    glfwSetMouseButtonCallback(window, OnMouseButton);
    glfwSetCursorPosCallback(window, OnCursor);
    glfwSetScrollCallback(window, OnScroll);
    glfwSetKeyCallback(window, OnKey);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    // The layout is the viewer's own (viewer.json): no imgui.ini.
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true);  // chains to the callbacks above
    ImGui_ImplOpenGL2_Init();
    size_t next_event = 0;
    const double t0 = glfwGetTime();
    int frame = 0;
    // Ctrl-C or SIGTERM: stop after this frame; no log or screenshot is left (exit 130).
    InstallStopHandlers("\nsemdp view: stopping\n");
    for (frame = 0;
         !glfwWindowShouldClose(window) && !StopRequested() && (frames < 0 || frame < frames);
         ++frame) {
      const double frame_start = glfwGetTime();
      glfwPollEvents();
      // A script's next event waits while a plan is being made, so that a scripted run does
      // the same things whatever the solver's speed (the frames go on meanwhile).
      for (; next_event < script.size() && script[next_event].frame <= frame && !app.planning();
           ++next_event) {
        const ui::InputEvent& e = script[next_event];
        if (e.kind == "down" || e.kind == "up")
          app.MouseButton(true, e.kind == "down", e.x, e.y, false);
        else if (e.kind == "move")
          app.MouseMove(e.x, e.y);
        else if (e.kind == "key")
          app.Key(e.key);
        else
          app.Set(e.name, e.value);
      }
      glfwGetFramebufferSize(window, &fw, &fh);
      app.Resize(fw, fh);
      // Due events held back for a plan: the simulation waits with them.
      const bool held = next_event < script.size() && script[next_event].frame <= frame;
      app.Update(!held);
      app.Render();
      ui::UseFontScale(app.view_layout().font_scale);  // between frames: may rebuild the atlas
      ImGui_ImplOpenGL2_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      app.BuildGui();
      ImGui::Render();
      glActiveTexture(GL_TEXTURE0);  // MuJoCo leaves unit 1 active
      ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());
      app.set_frame_ms(1e3 * (glfwGetTime() - frame_start));
      app.LogFrame(frame);
      if (!shot.empty() && frames > 0 && frame == frames - 1) {
        std::vector<uint8_t> rgb(3 * static_cast<size_t>(fw) * fh);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadBuffer(GL_BACK);
        glReadPixels(0, 0, fw, fh, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
        ui::WritePngAtomic(shot, rgb, fw, fh);
        std::printf("wrote %s (%dx%d, frame %d)\n", shot.c_str(), fw, fh, frame);
      }
      glfwSwapBuffers(window);
    }
    const double secs = glfwGetTime() - t0;
    std::fprintf(stderr, "semdp view: %d frames in %.1f s, %.1f frames/s at %dx%d\n", frame, secs,
                 frame / std::max(secs, 1e-9), fw, fh);
    if (!StopRequested()) app.FinishLog();
    if (!fresh) app.settings().Save();
    ImGui_ImplOpenGL2_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    g_app = nullptr;
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  ThrowIfStopRequested();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const std::exception& e) {
    return semdp::ReportError("semdp view", e);
  }
}
