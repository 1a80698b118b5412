#include "ui/session/viewer_keys.h"

#include <array>
#include <utility>

namespace semdp::ui {

namespace {

constexpr std::array<std::pair<ViewerKey, const char*>, 11> kKeys = {{
    {ViewerKey::kPause, "space"},
    {ViewerKey::kStepEnv, "right"},
    {ViewerKey::kStepHigh, "n"},
    {ViewerKey::kReset, "r"},
    {ViewerKey::kCommit, "enter"},
    {ViewerKey::kCancel, "escape"},
    {ViewerKey::kHelp, "f1"},
    {ViewerKey::kTopCamera, "t"},
    {ViewerKey::kFollowCamera, "f"},
    {ViewerKey::kToggleLeft, "tab"},
    {ViewerKey::kToggleRight, "shift+tab"},
}};

}  // namespace

std::optional<ViewerKey> ParseViewerKey(const std::string& name) {
  for (const auto& [key, n] : kKeys)
    if (name == n) return key;
  return std::nullopt;
}

const char* ViewerKeyName(ViewerKey key) {
  for (const auto& [k, n] : kKeys)
    if (k == key) return n;
  return "?";
}

std::string ViewerKeyNames() {
  std::string s;
  for (const auto& [k, n] : kKeys) s += (s.empty() ? "" : ", ") + std::string(n);
  return s;
}

}  // namespace semdp::ui
