#include "ui/session/persisted_settings.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <type_traits>

#include "engine/core/error.h"
#include "engine/core/files.h"
#include "engine/core/json.h"
#include "engine/env/episode_end.h"

namespace semdp::ui {

std::string PersistedSettings::Path() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  const std::string base = xdg && *xdg ? xdg : std::string(home ? home : ".") + "/.config";
  return base + "/semdp/viewer.json";
}

PersistedSettings PersistedSettings::Load() {
  PersistedSettings s;
  if (!std::filesystem::exists(Path())) return s;
  try {
    const Json j = Json::Parse(ReadUserFile(Path()));
    auto text = [&](const char* key, std::string* out) {
      if (j.Has(key)) *out = j.Get(key).AsString();
    };
    auto number = [&](const char* key, auto* out) {
      if (j.Has(key))
        *out = static_cast<std::remove_reference_t<decltype(*out)>>(j.Get(key).AsNumber());
    };
    auto flag = [&](const char* key, bool* out) {
      if (j.Has(key)) *out = j.Get(key).AsBool();
    };
    text("overlays", &s.overlays);
    text("camera", &s.camera);
    text("policy", &s.policy);
    number("eps", &s.eps_m);
    text("solver", &s.solver);
    text("at_end", &s.at_end);
    number("window_w", &s.window_w);
    number("window_h", &s.window_h);
    flag("left_column", &s.left_column);
    flag("right_column", &s.right_column);
    number("left_width_px", &s.left_width_px);
    number("right_width_px", &s.right_width_px);
    number("bottom_height_px", &s.bottom_height_px);
    // Sizes from a hand-edited file: out of range is the default.
    if (!(s.window_w >= 16 && s.window_w <= 8192 && s.window_h >= 16 && s.window_h <= 8192))
      s.window_w = 1280, s.window_h = 720;
    for (float* px : {&s.left_width_px, &s.right_width_px, &s.bottom_height_px})
      if (!(*px >= 0 && *px <= 8192)) *px = 0;
    try {
      ParseAtEpisodeEnd(s.at_end);
    } catch (const Error&) {
      s.at_end = PersistedSettings().at_end;  // a hand-edited name that is none of them
    }
    if (s.policy != "mouse" && s.policy != "scripted" && s.policy != "random" &&
        !std::filesystem::exists(s.policy))
      s.policy = "scripted";  // the remembered checkpoint is gone
  } catch (const Error& e) {
    std::fprintf(stderr, "semdp view: warning: ignoring %s (%s)\n", Path().c_str(), e.what());
    s = PersistedSettings();
  }
  return s;
}

void PersistedSettings::Save() const {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(Path()).parent_path(), ec);
  Json j = Json::Object();
  j.Set("overlays", overlays)
      .Set("camera", camera)
      .Set("policy", policy)
      .Set("eps", eps_m)
      .Set("solver", solver)
      .Set("at_end", at_end)
      .Set("window_w", window_w)
      .Set("window_h", window_h)
      .Set("left_column", left_column)
      .Set("right_column", right_column)
      .Set("left_width_px", static_cast<double>(left_width_px))
      .Set("right_width_px", static_cast<double>(right_width_px))
      .Set("bottom_height_px", static_cast<double>(bottom_height_px));
  WriteFileAtomic(Path(), j.Dump() + "\n");
}

}  // namespace semdp::ui
