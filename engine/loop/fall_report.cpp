#include "engine/loop/fall_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/core/error.h"
#include "engine/core/json.h"

namespace semdp {
namespace {

struct Frame {
  uint64_t seed = 0;
  int step = 0;
  double time_s = 0, up_z = 1, torso_x = 0, torso_y = 0, torso_z = 0;
  bool planned = false, target_last = false, flipped = false;
  double subgoal_x = 0, subgoal_y = 0;
};

const Json& Field(const Json& j, const char* key) {
  if (!j.Has(key))
    throw Error(ErrorKind::kBadInput,
                std::string("no \"") + key + "\" (not a sidecar of the SE-MDP loop: semdp record)");
  return j.Get(key);
}

// Reads the fields the report needs; every error names the line.
Frame ParseFrame(const std::string& text, int line) {
  Frame f;
  try {
    const Json j = Json::Parse(text);
    if (!j.is_object()) throw Error(ErrorKind::kBadInput, "not a JSON object");
    // `record` of a baseline's checkpoint writes its actions and no plan: nothing to sort by.
    // Its lines say so in `method`; older sidecars have no such key, and then the fields tell.
    const bool baseline =
        j.Has("method")
            ? j.Get("method").is_string() && j.Get("method").AsString() != "semdp"
            : !j.Has("planned") && j.Has("action") && j.Has("lambda") && j.Get("lambda").is_null();
    if (baseline)
      throw Error(ErrorKind::kBadInput,
                  "a baseline's frame (raw actions, no plan): the falls are sorted by what the "
                  "SE-MDP loop was doing, so only its sidecars can be read");
    f.seed = Field(j, "episode_seed").AsUint64();
    const long long step = Field(j, "step").AsInt64();
    if (step < 1 || step > 1000000000LL)
      throw Error(ErrorKind::kBadInput, "step below 1 or above 1e9");
    f.step = static_cast<int>(step);
    f.time_s = Field(j, "time_s").AsNumber();
    f.up_z = Field(j, "robot_up_z").AsNumber();
    const Json& robot = Field(j, "robot");
    if (robot.size() != 3) throw Error(ErrorKind::kBadInput, "robot is not [x, y, z]");
    f.torso_x = robot[0].AsNumber();
    f.torso_y = robot[1].AsNumber();
    f.torso_z = robot[2].AsNumber();
    f.planned = Field(j, "planned").AsBool();
    f.target_last = Field(j, "target_last").AsBool();
    f.flipped = Field(j, "flipped").AsBool();
    const Json& sg = Field(j, "subgoal");
    if (sg.size() != 2) throw Error(ErrorKind::kBadInput, "subgoal is not [x, y]");
    f.subgoal_x = sg[0].AsNumber();
    f.subgoal_y = sg[1].AsNumber();
    for (double v : {f.time_s, f.up_z, f.torso_x, f.torso_y, f.torso_z, f.subgoal_x, f.subgoal_y})
      if (!std::isfinite(v))
        throw Error(ErrorKind::kBadInput, "a non-finite pose, time or subgoal");
  } catch (const Error& e) {
    throw Error(ErrorKind::kBadInput, "line " + std::to_string(line) + ": " + e.what());
  }
  return f;
}

// The band of `value` among `bands` with upper edges `tops` (the last band is open).
int Band(double value, const double* tops, int bands) {
  int band = 0;
  while (band < bands - 1 && value >= tops[band]) ++band;
  return band;
}
int SpeedBand(double mps) {
  return Band(mps, kSpeedBandTopMps, kSpeedBands);
}
int TurnBand(double deg) {
  return Band(deg, kTurnBandTopDeg, kTurnBands);
}

// Walking speed at frame i (see kSpeedSteps); 0 at the first frame or if no time passed.
double SpeedAt(const std::vector<Frame>& frames, size_t i) {
  const size_t from = i >= static_cast<size_t>(kSpeedSteps) ? i - kSpeedSteps : 0;
  const double dt = frames[i].time_s - frames[from].time_s;
  if (i == from || !(dt > 0)) return 0;
  return std::hypot(frames[i].torso_x - frames[from].torso_x,
                    frames[i].torso_y - frames[from].torso_y) /
         dt;
}

EpisodeFall Analyze(const std::vector<Frame>& frames, FallReport* report) {
  EpisodeFall ep;
  ep.seed = frames.front().seed;
  ep.steps = frames.back().step;
  ep.flipped = frames.back().flipped;
  ep.min_torso_z_m = std::numeric_limits<double>::infinity();
  std::vector<LoopActivity> activity(frames.size());
  double anchor_x = frames.front().subgoal_x, anchor_y = frames.front().subgoal_y;
  int anchor_step = frames.front().step;  // since when the subgoal has stayed near the anchor
  std::vector<double> turn_deg(frames.size(), 0.0);  // the turn of each frame's plan
  bool has_heading = false;
  double heading = 0, turn = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    const Frame& f = frames[i];
    if (f.planned) {
      const double dx = f.subgoal_x - f.torso_x, dy = f.subgoal_y - f.torso_y;
      turn = 0;
      if (std::hypot(dx, dy) >= kTurnMinSubgoalM) {
        const double h = std::atan2(dy, dx);
        if (has_heading) turn = std::fabs(std::remainder(h - heading, 2 * M_PI)) * 180 / M_PI;
        heading = h, has_heading = true;
      }
    }
    turn_deg[i] = turn;
    if (std::hypot(f.subgoal_x - anchor_x, f.subgoal_y - anchor_y) > kParkedSubgoalMoveM) {
      anchor_x = f.subgoal_x, anchor_y = f.subgoal_y, anchor_step = f.step;
    }
    LoopActivity a = LoopActivity::kWalking;
    if (f.target_last)
      a = f.step - anchor_step >= kParkedSteps ? LoopActivity::kParked : LoopActivity::kPlanEnd;
    activity[i] = a;
    if (a == LoopActivity::kWalking) {
      ++report->walking_steps_at_speed[SpeedBand(SpeedAt(frames, i))];
      ++report->walking_steps_at_turn[TurnBand(turn_deg[i])];
    }
    ++ep.steps_in[static_cast<int>(a)];
    ++report->steps_in[static_cast<int>(a)];
    ep.min_torso_z_m = std::min(ep.min_torso_z_m, f.torso_z);
  }
  if (ep.flipped) {
    ep.tipped = frames.back().up_z < kTippedUpZ;
    size_t start = frames.size() - 1;
    if (frames[start].up_z < kTiltedUpZ)
      while (start > 0 && frames[start - 1].up_z < kTiltedUpZ) --start;
    ep.fall_start_step = frames[start].step;
    ep.activity_at_fall = activity[start];
    // The speed before the fall: at the fall's first frame the robot is already tipping.
    ep.speed_at_fall_mps = SpeedAt(frames, start > 0 ? start - 1 : 0);
    ep.turn_at_fall_deg = turn_deg[start];
    if (ep.activity_at_fall == LoopActivity::kWalking) {
      ++report->walking_falls_at_speed[SpeedBand(ep.speed_at_fall_mps)];
      ++report->walking_falls_at_turn[TurnBand(ep.turn_at_fall_deg)];
    }
    ++report->falls_in[static_cast<int>(ep.activity_at_fall)];
    ++(ep.tipped ? report->tips : report->sinks);
  }
  return ep;
}

std::string FormatFixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// "name   steps env steps, falls falls began there (rate per 1000)", the name padded to `width`.
std::string RateRow(const std::string& name, int width, int steps, int falls) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-*s %7d env steps, %3d falls began there (%.2f per 1000)\n",
                width, name.c_str(), steps, falls, steps > 0 ? 1000.0 * falls / steps : 0.0);
  return buf;
}

// "< a unit", "a-b unit" or ">= b unit" for band `band` of `bands` with upper edges `tops`.
std::string BandLabel(int band, const double* tops, int bands, int digits, const char* unit) {
  char buf[64];
  if (band == 0)
    std::snprintf(buf, sizeof buf, "< %.*f %s", digits, tops[0], unit);
  else if (band == bands - 1)
    std::snprintf(buf, sizeof buf, ">= %.*f %s", digits, tops[band - 1], unit);
  else
    std::snprintf(buf, sizeof buf, "%.*f-%.*f %s", digits, tops[band - 1], digits, tops[band],
                  unit);
  return buf;
}

}  // namespace

const char* LoopActivityName(LoopActivity a) {
  switch (a) {
    case LoopActivity::kWalking:
      return "walking";
    case LoopActivity::kPlanEnd:
      return "plan_end";
    case LoopActivity::kParked:
      return "parked";
  }
  return "?";
}

FallReport ReadFallReport(const std::string& text) {
  FallReport report;
  std::vector<Frame> episode;
  size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string s = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    if (s.find_first_not_of(" \t\r") == std::string::npos) continue;
    const Frame f = ParseFrame(s, line);
    if (!episode.empty() && (f.seed != episode.back().seed || f.step <= episode.back().step)) {
      report.episodes.push_back(Analyze(episode, &report));
      episode.clear();
    }
    episode.push_back(f);
  }
  if (!episode.empty()) report.episodes.push_back(Analyze(episode, &report));
  if (report.episodes.empty()) throw Error(ErrorKind::kBadInput, "no frames in the sidecar");
  return report;
}

std::string FallReportCsv(const FallReport& r) {
  std::string out =
      "seed,steps,flipped,kind,fall_start_step,activity_at_fall,steps_walking,steps_plan_end,"
      "steps_parked,min_torso_z_m,speed_at_fall_mps,turn_at_fall_deg\n";
  char buf[256];
  for (const EpisodeFall& e : r.episodes) {
    std::snprintf(buf, sizeof buf, "%llu,%d,%d,%s,%d,%s,%d,%d,%d,%.4f,%s,%s\n",
                  static_cast<unsigned long long>(e.seed), e.steps, e.flipped ? 1 : 0,
                  !e.flipped ? "" : (e.tipped ? "tip" : "sink"), e.flipped ? e.fall_start_step : 0,
                  e.flipped ? LoopActivityName(e.activity_at_fall) : "", e.steps_in[0],
                  e.steps_in[1], e.steps_in[2], e.min_torso_z_m,
                  e.flipped ? FormatFixed(e.speed_at_fall_mps, 3).c_str() : "",
                  e.flipped ? FormatFixed(e.turn_at_fall_deg, 1).c_str() : "");
    out += buf;
  }
  return out;
}

std::string FallReportSummary(const FallReport& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%zu episodes, %d ended by a fall: %d tipped over, %d sank upright\n",
                r.episodes.size(), r.tips + r.sinks, r.tips, r.sinks);
  std::string out = buf;
  for (int a = 0; a < kLoopActivities; ++a)
    out += RateRow(LoopActivityName(static_cast<LoopActivity>(a)), 9, r.steps_in[a], r.falls_in[a]);
  for (int band = 0; band < kSpeedBands; ++band)
    out += RateRow("  walking " + BandLabel(band, kSpeedBandTopMps, kSpeedBands, 1, "m/s"), 21,
                   r.walking_steps_at_speed[band], r.walking_falls_at_speed[band]);
  for (int band = 0; band < kTurnBands; ++band)
    out +=
        RateRow("  walking, plan turned " + BandLabel(band, kTurnBandTopDeg, kTurnBands, 0, "deg"),
                33, r.walking_steps_at_turn[band], r.walking_falls_at_turn[band]);
  return out;
}

}  // namespace semdp
