#include "engine/loop/robot_trail.h"

#include <string>

#include "engine/core/error.h"

namespace semdp {

RobotTrail::RobotTrail(int capacity) : capacity_(capacity) {
  if (capacity < 1) ThrowRuntime("RobotTrail: capacity must be at least 1");
}

void RobotTrail::Clear() {
  blocks_.clear();
  skip_ = 0;
  filling_ = 0;
}

void RobotTrail::Push(const Vec2& position) {
  filling_block_[static_cast<size_t>(filling_++)] = position;
  if (filling_ == kBlock) {
    blocks_.push_back(std::make_shared<const Block>(filling_block_));
    filling_ = 0;
  }
  if (size() <= capacity_) return;
  // Drop the oldest. skip_ counts the dropped positions of the oldest block, or of the block
  // being filled while there is none; a block all of whose positions are dropped goes.
  if (++skip_ == kBlock) {
    blocks_.erase(blocks_.begin());
    skip_ = 0;
  }
}

const Vec2& RobotTrail::operator[](int i) const {
  if (i < 0 || i >= size())
    ThrowRuntime("RobotTrail: position " + std::to_string(i) + " of " + std::to_string(size()));
  const int k = i + skip_;
  const int block = k / kBlock;
  if (block < static_cast<int>(blocks_.size()))
    return (*blocks_[static_cast<size_t>(block)])[static_cast<size_t>(k % kBlock)];
  return filling_block_[static_cast<size_t>(k - static_cast<int>(blocks_.size()) * kBlock)];
}

}  // namespace semdp
