#include "ui/session/input_script.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/cli/cli.h"
#include "engine/core/error.h"

namespace semdp::ui {

std::vector<InputEvent> ParseInputScript(const std::string& text, const std::string& path) {
  std::vector<InputEvent> events;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ss(line);
    std::vector<std::string> w;
    for (std::string t; ss >> t;) w.push_back(t);
    if (w.empty()) continue;
    const std::string where = path + ":" + std::to_string(number);
    auto bad = [&](const std::string& why) { ThrowBadInput(where + ": " + why); };
    InputEvent e;
    e.line = number;
    if (w.size() < 2) bad("expected '<frame> <event> ...'");
    const long long frame = cli::ParseInt(w[0], where + " frame");
    if (frame < 0 || frame > kMaxScriptFrame)
      bad("frame must be within 0.." + std::to_string(kMaxScriptFrame));
    e.frame = static_cast<int>(frame);
    e.kind = w[1];
    if (e.kind == "down" || e.kind == "move" || e.kind == "up") {
      if (w.size() != 4) bad(e.kind + " takes x y");
      e.x = cli::ParseDouble(w[2], where + " x", false);
      e.y = cli::ParseDouble(w[3], where + " y", false);
      // Window pixels: anything beyond the largest window is a mistake, not a position.
      if (std::fabs(e.x) > kMaxWindowSide || std::fabs(e.y) > kMaxWindowSide)
        bad("x and y are window pixels within +-" +
            std::to_string(static_cast<int>(kMaxWindowSide)));
    } else if (e.kind == "key") {
      if (w.size() != 3) bad("key takes a name");
      e.name = w[2];
      const std::optional<ViewerKey> key = ParseViewerKey(e.name);
      if (!key) bad("unknown key '" + e.name + "' (valid: " + ViewerKeyNames() + ")");
      e.key = *key;
    } else if (e.kind == "set") {
      if (w.size() != 4) bad("set takes a name and a value");
      e.name = w[2];
      e.value = w[3];
    } else {
      bad("unknown event '" + e.kind + "' (valid: down, move, up, key, set)");
    }
    events.push_back(e);
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const InputEvent& a, const InputEvent& b) { return a.frame < b.frame; });
  return events;
}

}  // namespace semdp::ui
