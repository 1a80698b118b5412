// The robot's last positions (the path the overlay draws), cheap to copy: the viewer keeps a
// copy in the snapshot of every env step. Full blocks of positions are immutable and shared
// between copies; only the block being filled is copied, so a snapshot holds about 0.6 KB of
// trail where a plain container of 400 positions held 6.4 KB. Copies may be read on other
// threads: nothing shared is ever written.
#pragma once
#include <array>
#include <cstddef>
#include <iterator>
#include <memory>
#include <vector>

#include "engine/planner/plan_problem.h"

namespace semdp {

constexpr int kPathHistorySteps = 400;  // robot positions kept for the path overlay

class RobotTrail {
 public:
  static constexpr int kBlock = 32;  // positions per shared block

  // At most `capacity` (>= 1) positions; the oldest go first.
  explicit RobotTrail(int capacity = kPathHistorySteps);

  void Clear();
  void Push(const Vec2& position);

  int size() const { return static_cast<int>(blocks_.size()) * kBlock - skip_ + filling_; }
  bool empty() const { return size() == 0; }
  int capacity() const { return capacity_; }
  // The i-th oldest position, 0 <= i < size().
  const Vec2& operator[](int i) const;
  const Vec2& front() const { return (*this)[0]; }
  const Vec2& back() const { return (*this)[size() - 1]; }

  class const_iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Vec2;
    using difference_type = std::ptrdiff_t;
    using pointer = const Vec2*;
    using reference = const Vec2&;
    const_iterator() = default;
    const_iterator(const RobotTrail* trail, int i) : trail_(trail), i_(i) {}
    reference operator*() const { return (*trail_)[i_]; }
    pointer operator->() const { return &(*trail_)[i_]; }
    const_iterator& operator++() {
      ++i_;
      return *this;
    }
    const_iterator operator++(int) {
      const_iterator before = *this;
      ++i_;
      return before;
    }
    bool operator==(const const_iterator& o) const { return i_ == o.i_ && trail_ == o.trail_; }
    bool operator!=(const const_iterator& o) const { return !(*this == o); }

   private:
    const RobotTrail* trail_ = nullptr;
    int i_ = 0;
  };
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size()}; }

 private:
  using Block = std::array<Vec2, kBlock>;
  int capacity_;
  std::vector<std::shared_ptr<const Block>> blocks_;  // full, oldest first
  int skip_ = 0;  // dropped positions of blocks_[0] (of filling_block_ while blocks_ is empty)
  Block filling_block_{};  // the newest positions, not yet shared
  int filling_ = 0;        // how many of filling_block_ are set
};

}  // namespace semdp
