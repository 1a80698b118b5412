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
  std::string name() const override { return "learned (" + path_ + ")"; }
  std::vector<double> Act(const Env& env, const TrackingTarget& target) override;

 private:
  std::string path_;
  std::unique_ptr<SacAgent> agent_;
};

}  // namespace semdp::learn
