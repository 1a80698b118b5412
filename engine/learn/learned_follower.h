// A follower trained by `semdp train-follower`: the SAC actor's mean action on FollowerInput.
#pragma once
#include <memory>
#include <string>

#include "engine/learn/sac.h"
#include "engine/loop/follower.h"

namespace semdp::learn {

class LearnedFollower : public Follower {
 public:
  // Throws semdp::Error (bad input) when the file is not a follower checkpoint for `robot`.
  LearnedFollower(const std::string& checkpoint, Robot robot);
  std::string name() const override;  // "learned (FILE NAME)"
  std::vector<double> Act(const Env& env, const TrackingTarget& target) override;

 private:
  std::string path_;
  std::unique_ptr<SacAgent> agent_;
};

// The FollowerLoader of every loop that may run learned followers (LoopSettings::load_follower).
std::unique_ptr<Follower> LoadLearnedFollower(const std::string& path, Robot robot);

// The checkpoint the loop should load: `given` if not empty; otherwise "" (the analytic
// follower) for Point, Car and Mass, and the shipped follower in `policies_dir` for the Ant,
// which has no analytic one. Throws semdp::Error (bad input) for an Ant with neither.
std::string ResolveFollowerPath(Robot robot, const std::string& given,
                                const std::string& policies_dir);
// How an evaluation names the follower behind a policy of training method `method`: the file
// ResolveFollowerPath gives, by its file name; "analytic"; or "none" for a baseline (raw actions).
std::string FollowerNameFor(Robot robot, const std::string& method, const std::string& given,
                            const std::string& policies_dir);

}  // namespace semdp::learn
