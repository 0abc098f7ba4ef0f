#pragma once
// The OPEN and FOCAL lists of focal search (Pearl & Kim 1982; ECBS, Barer et al. 2014).
//
// OPEN holds every item, ordered by its lower bound f. FOCAL holds the items whose focal value
// (the cost that the bound is about, never below f) is at most w times the least f in OPEN,
// ordered by the caller's secondary measure (fewest conflicts). The bound only rises: it is w
// times the largest least-f seen, which stays a lower bound on the optimum when every least-f
// is one (as in A* with an admissible, consistent f and reopening). Items that fall within a
// risen bound move from a waiting list, ordered by focal value, into FOCAL, each once.
#include <set>
#include <utility>
#include <vector>

namespace mapf {

/// Less(a, b): a is preferred (popped first) over b within FOCAL; ties go to the earlier push.
template <class Item, class Less>
class FocalList {
 public:
  explicit FocalList(double w, Less less = Less()) : w_(w), focal_(Order{this, less}) {}
  FocalList(const FocalList&) = delete;  // FOCAL's order points back at this list
  FocalList& operator=(const FocalList&) = delete;

  bool empty() const { return open_.empty(); }
  void clear() {
    slots_.clear();
    open_.clear();
    waiting_.clear();
    focal_.clear();
    fMin_ = -kNone;
  }
  /// Adds `item` with lower bound f and focal value v >= f.
  void push(double f, double v, Item item) {
    const int id = static_cast<int>(slots_.size());
    slots_.push_back({f, v, std::move(item), false});
    open_.insert({f, id});
    admit(id);
  }
  /// Drops from the front of OPEN the items that stale(item) calls stale, then pops FOCAL's
  /// best into `out`. False when no item is left.
  template <class Stale>
  bool pop(Item& out, Stale stale) {
    while (!open_.empty() && stale(slots_[open_.begin()->second].item)) erase(open_.begin()->second);
    if (open_.empty()) return false;
    raise(open_.begin()->first);
    const int id = *focal_.begin();
    erase(id);  // (before the item is read out: FOCAL's order reads it)
    out = slots_[id].item;
    return true;
  }
  /// Pops OPEN's front instead (the least f; after dropping stale ones as pop does).
  template <class Stale>
  bool popLeast(Item& out, Stale stale) {
    while (!open_.empty() && stale(slots_[open_.begin()->second].item)) erase(open_.begin()->second);
    if (open_.empty()) return false;
    raise(open_.begin()->first);
    const int id = open_.begin()->second;
    erase(id);
    out = slots_[id].item;
    return true;
  }
  /// The largest least-f seen (call after pop): the lower bound behind the focal bound.
  double lowerBound() const { return fMin_; }
  /// w times that: every item in FOCAL has a focal value at most this.
  double bound() const { return w_ * fMin_; }

 private:
  static constexpr double kNone = 1e308;
  struct Slot {
    double f, v;
    Item item;
    bool inFocal;
  };
  struct Order {
    const FocalList* list;
    Less less;
    bool operator()(int a, int b) const {
      const Item &x = list->slots_[a].item, &y = list->slots_[b].item;
      if (less(x, y)) return true;
      if (less(y, x)) return false;
      return a < b;
    }
  };
  void admit(int id) {
    Slot& s = slots_[id];
    if (s.v <= bound()) {
      s.inFocal = true;
      focal_.insert(id);
    } else {
      waiting_.insert({s.v, id});
    }
  }
  void raise(double fMin) {
    if (fMin <= fMin_) return;
    fMin_ = fMin;
    while (!waiting_.empty() && waiting_.begin()->first <= bound()) {
      const int id = waiting_.begin()->second;
      waiting_.erase(waiting_.begin());
      slots_[id].inFocal = true;
      focal_.insert(id);
    }
  }
  void erase(int id) {
    Slot& s = slots_[id];
    open_.erase({s.f, id});
    if (s.inFocal)
      focal_.erase(id);
    else
      waiting_.erase({s.v, id});
  }

  double w_;
  double fMin_ = -kNone;
  std::vector<Slot> slots_;
  std::set<std::pair<double, int>> open_;
  std::set<std::pair<double, int>> waiting_;
  std::set<int, Order> focal_;
};

}  // namespace mapf
